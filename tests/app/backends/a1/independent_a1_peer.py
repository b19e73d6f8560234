#!/usr/bin/env python3
"""An independent fake A1 for `ptnav run --backend a1` (the "fake A1 that is not ours" check).

It shares no code with ptnav's C++ codec: the HighState 265-byte layout and the checksum are
written here again from the protocol description (app/backends/a1/README.md) with socket and
struct only. The robot is an ideal kinematic body that follows mode-2 commands. It runs
`ptnav run SCENARIO --backend a1 ...` against itself and checks every HighCmd it receives:
113 bytes, a valid checksum, levelFlag 0, |v| <= 1 m/s, >= 400 Hz, the goal reached and the
stop burst (>= 100 ms of mode 0, zero velocity) at the end.

  --faults          every 7th state is followed by a copy with a broken checksum and every 11th by
                    a short (100 B) datagram: the run must still reach the goal, and its report must
                    count them as rejected
  --silent-after S  S seconds after the first moving command the robot falls silent (no more
                    states): the first zero-velocity command must come within 100 ms of the last
                    state, no moving command after it, and the run must exit non-zero (link lost)

usage: independent_a1_peer.py PTNAV_BIN SCENARIO_FILE [--faults] [--silent-after S]
"""
import json
import math
import os
import select
import socket
import struct
import subprocess
import sys
import tempfile
import time

POLY = 0x04C11DB7


def crc_bitwise(data):
    """CRC-32 (poly 0x04C11DB7, init 0xFFFFFFFF, MSB first, no reflection, no final xor) over
    the first len//4 - 1 little-endian 32-bit words, bit by bit (the definition)."""
    reg = 0xFFFFFFFF
    for i in range(len(data) // 4 - 1):
        (word,) = struct.unpack_from("<I", data, 4 * i)
        for bit in range(31, -1, -1):
            top = reg & 0x80000000
            reg = (reg << 1) & 0xFFFFFFFF
            if top:
                reg ^= POLY
            if (word >> bit) & 1:
                reg ^= POLY
    return reg


# The same register a byte at a time: each little-endian word is fed most significant byte first.
TABLE = []
for _b in range(256):
    _r = _b << 24
    for _ in range(8):
        _r = ((_r << 1) ^ POLY) & 0xFFFFFFFF if _r & 0x80000000 else (_r << 1) & 0xFFFFFFFF
    TABLE.append(_r)


def crc(data):
    reg = 0xFFFFFFFF
    n = (len(data) // 4 - 1) * 4
    for i in range(0, n, 4):
        for k in (3, 2, 1, 0):
            reg = ((reg << 8) & 0xFFFFFFFF) ^ TABLE[((reg >> 24) ^ data[i + k]) & 0xFF]
    return reg


for _probe in (bytes(113), bytes(range(113)), bytes(265)):
    assert crc(_probe) == crc_bitwise(_probe), "table and bitwise checksums disagree"
assert crc(bytes(113)) == 0x3040C10F, "checksum vector (27 zero words)"
assert crc(bytes(265)) == 0x27F16A76, "checksum vector (65 zero words)"


def high_state(mode, x, y, yaw, vx, vy, wz):
    b = bytearray(265)
    b[10] = mode
    # IMU quaternion (w, x, y, z) at 15, rpy at 55
    struct.pack_into("<4f", b, 15, math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
    struct.pack_into("<3f", b, 55, 0.0, 0.0, yaw)
    struct.pack_into("<3f", b, 73, x, y, 0.0)      # position
    struct.pack_into("<f", b, 85, 0.28)            # bodyHeight
    struct.pack_into("<3f", b, 89, vx, vy, 0.0)    # velocity (body frame)
    struct.pack_into("<f", b, 101, wz)             # yawSpeed
    struct.pack_into("<4h", b, 201, 100, 100, 100, 100)  # footForce
    struct.pack_into("<I", b, 261, crc(b))
    return bytes(b)


def main():
    ptnav, scenario = sys.argv[1], sys.argv[2]
    faults = "--faults" in sys.argv[3:]
    silent_after = None
    if "--silent-after" in sys.argv[3:]:
        silent_after = float(sys.argv[sys.argv.index("--silent-after") + 1])
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    report = os.path.join(tempfile.mkdtemp(), "report.json")
    proc = subprocess.Popen([ptnav, "run", scenario, "--backend", "a1", "--a1-address", f"127.0.0.1:{port}",
                             "--a1-local-port", "0", "--map", "exact", "--headless", "--report", report,
                             "--timeout", "60"])
    # the robot: odometry starts at (0, 0, heading 0)
    x = y = yaw = 0.0
    vx = vy = wz = 0.0
    mode = 0
    client = None
    cmds = []  # (t, size, crc_ok, level_flag, mode, vx, vy, yaw_speed)
    t0 = time.monotonic()
    last = t0
    next_send = t0
    sent = 0
    first_move = None   # when the first moving command arrived [s since t0]
    last_state = None   # when the last state was sent before falling silent [s since t0]
    while proc.poll() is None:
        now = time.monotonic()
        r, _, _ = select.select([sock], [], [], max(0.0, next_send - now))
        if r:
            data, client = sock.recvfrom(2048)
            ok = len(data) == 113 and struct.unpack_from("<I", data, 109)[0] == crc(data)
            m = data[10] if len(data) > 10 else -1
            v = struct.unpack_from("<2f", data, 41) if len(data) >= 49 else (0.0, 0.0)
            w = struct.unpack_from("<f", data, 49)[0] if len(data) >= 53 else 0.0
            cmds.append((time.monotonic() - t0, len(data), ok, data[0] if data else -1, m, v[0], v[1], w))
            if ok and data[0] == 0:
                mode = m
                vx, vy, wz = (v[0], v[1], w) if m == 2 else (0.0, 0.0, 0.0)
                if first_move is None and m == 2 and (v[0] or v[1] or w):
                    first_move = cmds[-1][0]
        now = time.monotonic()
        if now >= next_send:
            dt = now - last
            last = now
            x += (vx * math.cos(yaw) - vy * math.sin(yaw)) * dt
            y += (vx * math.sin(yaw) + vy * math.cos(yaw)) * dt
            yaw += wz * dt
            silent = (silent_after is not None and first_move is not None
                      and now - t0 >= first_move + silent_after)
            if client and not silent:
                state = high_state(mode, x, y, yaw, vx, vy, wz)
                sock.sendto(state, client)
                last_state = time.monotonic() - t0
                sent += 1
                if faults and sent % 7 == 0:  # the same state with its checksum broken
                    sock.sendto(state[:-4] + bytes(b ^ 0x5A for b in state[-4:]), client)
                if faults and sent % 11 == 0:  # a short datagram
                    sock.sendto(state[:100], client)
            next_send += 0.002
    # drain what is left (the stop burst may still be in the socket)
    sock.setblocking(False)
    try:
        while True:
            data, _ = sock.recvfrom(2048)
            ok = len(data) == 113 and struct.unpack_from("<I", data, 109)[0] == crc(data)
            v = struct.unpack_from("<2f", data, 41)
            cmds.append((time.monotonic() - t0, len(data), ok, data[0], data[10], v[0], v[1],
                         struct.unpack_from("<f", data, 49)[0]))
    except BlockingIOError:
        pass

    failures = []
    with open(report) as f:
        rep = json.load(f)
    goals = rep.get("goals", [])
    if silent_after is not None:
        return check_silence(proc, cmds, last_state, rep, failures)
    if proc.returncode != 0:
        failures.append(f"ptnav run exited {proc.returncode}")
    if not goals or not all(g.get("reached") for g in goals):
        failures.append(f"goals not reached: {goals}")
    if faults:
        link = rep.get("a1_link", {})
        if link.get("rejected_crc", 0) < sent // 7 * 0.9 or link.get("rejected_length", 0) < sent // 11 * 0.9:
            failures.append(f"injected {sent // 7} bad checksums and {sent // 11} short datagrams; the report counts "
                            f"{link.get('rejected_crc')} and {link.get('rejected_length')}")
        print(f"independent peer: injected {sent // 7} bad-checksum and {sent // 11} short datagrams among {sent} "
              f"states; rejected_crc {link.get('rejected_crc')}, rejected_length {link.get('rejected_length')}")
    if not cmds:
        failures.append("no HighCmd received")
    else:
        bad = [c for c in cmds if c[1] != 113 or not c[2] or c[3] != 0]
        if bad:
            failures.append(f"{len(bad)} HighCmds not 113 B / bad crc / levelFlag != 0, first {bad[0]}")
        fast = [c for c in cmds if math.hypot(c[5], c[6]) > 1.0]
        if fast:
            failures.append(f"{len(fast)} HighCmds with |v| > 1 m/s, first {fast[0]}")
        span = cmds[-1][0] - cmds[0][0]
        rate = (len(cmds) - 1) / span if span > 0 else 0
        if rate < 400:
            failures.append(f"HighCmd rate {rate:.0f} Hz < 400 Hz")
        walked = sum(1 for c in cmds if c[4] == 2)
        if walked == 0:
            failures.append("never walked (no mode 2)")
        # the stop burst: the trailing mode-0 zero-velocity run lasts >= 100 ms
        i = len(cmds) - 1
        while i >= 0 and cmds[i][4] == 0 and cmds[i][5] == 0 and cmds[i][6] == 0 and cmds[i][7] == 0:
            i -= 1
        tail = cmds[i + 1:]
        burst = tail[-1][0] - tail[0][0] if len(tail) > 1 else 0.0
        if burst < 0.100 or len(tail) < 51:
            failures.append(f"stop burst lasted {burst * 1e3:.0f} ms (< 100 ms)")
        print(f"independent peer: {len(cmds)} HighCmds at {rate:.0f} Hz, {walked} in mode 2, "
              f"stop burst {burst * 1e3:.0f} ms, time to goal {goals[-1].get('time') if goals else None} s")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


def check_silence(proc, cmds, last_state, rep, failures):
    """The robot fell silent after last_state: zero commands within 100 ms, none moving after,
    a non-zero exit."""
    moving = lambda c: c[5] != 0 or c[6] != 0 or c[7] != 0
    after = [c for c in cmds if c[0] > last_state]
    first_zero = next((c for c in after if not moving(c)), None)
    if first_zero is None:
        failures.append("no zero-velocity command after the robot fell silent")
    else:
        latency = (first_zero[0] - last_state) * 1e3
        if latency > 100:
            failures.append(f"first zero-velocity command {latency:.1f} ms after the last state (> 100 ms)")
        late = [c for c in after if c[0] > first_zero[0] and moving(c)]
        if late:
            failures.append(f"{len(late)} moving commands after the stop, first {late[0]}")
        print(f"independent peer: fell silent at t={last_state:.3f} s; first zero-velocity command "
              f"{latency:.1f} ms later; ptnav exited {proc.returncode} ({rep.get('outcome')}: {rep.get('reason')})")
    if proc.returncode == 0:
        failures.append("ptnav run exited 0 after the robot fell silent")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
