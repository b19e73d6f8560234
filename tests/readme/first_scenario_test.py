#!/usr/bin/env python3
"""Runs README.md's "Your first scenario" as written, so the walk-through cannot rot.

From the section between "## Your first scenario" and the next "## " heading, in order:
  - a ```yaml block whose first line is "# NAME.yaml" is written to NAME.yaml;
  - a ```sh block's lines are run one by one with bash (exit status 0 expected), in a fresh
    temporary directory, with `ptnav` resolved to $PTNAV_BIN (default build/release/app/ptnav)
    through a PATH entry, as a user has it after the quick start;
  - a ```text block right after a ```sh block is the expected output: each of its non-empty lines
    must occur, in order, in that block's combined stdout+stderr, where "…" stands for any text.
`ptnav view` serves until Ctrl-C, so the test adds `--port 0 --seconds 1` to it. A report that the
walk-through writes (`--report FILE`) is validated against app/nav/run_report.schema.json.

Usage: python3 tests/readme/first_scenario_test.py [README.md]   (from the repository root)
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import jsonschema

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def section(text, title="## Your first scenario"):
    start = text.find("\n" + title)
    if start < 0:
        raise SystemExit(f"README: no section '{title}'")
    end = text.find("\n## ", start + len(title) + 1)
    return text[start:end if end >= 0 else len(text)]


def blocks(sec):
    """The fenced blocks of the section: [(language, lines)]."""
    return [(m.group(1), m.group(2).splitlines()) for m in re.finditer(r"```(\w*)\n(.*?)```", sec, re.S)]


def excerpt_matches(expected_lines, output):
    pos = 0
    for line in expected_lines:
        if not line.strip():
            continue
        pattern = ".*?".join(re.escape(part) for part in line.strip().split("…"))
        m = re.compile(pattern).search(output, pos)
        if not m:
            return f"expected output line not found (in order): {line!r}"
        pos = m.end()
    return None


def main():
    readme = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "README.md")
    ptnav = os.path.abspath(os.environ.get("PTNAV_BIN", os.path.join(ROOT, "build/release/app/ptnav")))
    sec = section(open(readme, encoding="utf-8").read())
    work = tempfile.mkdtemp(prefix="ptnav_readme_")
    bindir = os.path.join(work, ".bin")
    os.makedirs(bindir)
    os.symlink(ptnav, os.path.join(bindir, "ptnav"))
    env = dict(os.environ, PATH=bindir + os.pathsep + os.environ.get("PATH", ""))
    failures, commands, last_output, reports = [], 0, None, []
    try:
        for lang, lines in blocks(sec):
            if lang == "yaml" and lines and re.fullmatch(r"#\s*\S+\.yaml", lines[0].strip()):
                name = lines[0].strip().lstrip("#").strip()
                with open(os.path.join(work, name), "w", encoding="utf-8") as f:
                    f.write("\n".join(lines[1:]) + "\n")
                print(f"[readme] wrote {name}", flush=True)
                last_output = None
            elif lang == "sh":
                last_output = ""
                for cmd in lines:
                    if not cmd.strip() or cmd.lstrip().startswith("#"):
                        continue
                    run = cmd
                    if re.match(r"\s*ptnav\s+view\b", cmd):
                        run = re.sub(r"\s+#.*$", "", cmd) + " --port 0 --seconds 1"
                    print(f"[readme] $ {cmd}", flush=True)
                    p = subprocess.run(["bash", "-c", run], cwd=work, env=env, stdout=subprocess.PIPE,
                                       stderr=subprocess.STDOUT, text=True, timeout=240)
                    commands += 1
                    last_output += p.stdout
                    if p.returncode != 0:
                        failures.append(f"`{cmd}` exited {p.returncode}:\n{p.stdout[-3000:]}")
                    m = re.search(r"--report\s+(\S+)", cmd)
                    if m:
                        reports.append(m.group(1))
            elif lang == "text" and last_output is not None:
                err = excerpt_matches(lines, last_output)
                if err:
                    failures.append(f"{err}\n--- output was ---\n{last_output[-3000:]}")
                last_output = None
        schema = json.load(open(os.path.join(ROOT, "app/nav/run_report.schema.json")))
        for r in reports:
            path = os.path.join(work, r)
            if not os.path.exists(path):
                failures.append(f"the report {r} was not written")
                continue
            errors = sorted(jsonschema.Draft202012Validator(schema).iter_errors(json.load(open(path))), key=str)
            failures += [f"{r}: {'/'.join(map(str, e.path))}: {e.message}" for e in errors]
    finally:
        shutil.rmtree(work, ignore_errors=True)
    if commands == 0:
        failures.append("the section has no commands")
    for f in failures:
        print(f"[readme] FAIL: {f}", file=sys.stderr)
    print(f"[readme] {commands} commands, {len(reports)} reports validated, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
