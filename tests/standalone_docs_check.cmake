# The repository stands alone (CONTRIBUTING.md H6): no tracked file may point at the documents of
# the reference library it was written from. Comments cite core/DESIGN.md and CONTRIBUTING.md.
# Run by ctest (standalone_docs_test); by hand: cmake -DROOT=. -P tests/standalone_docs_check.cmake
# The names are built from pieces so that this file does not match itself.
set(names
  "../sha" "red"
  "/work/sha" "red"
  "planning-" "anchors"
  "wave2-" "anchors"
  "A1-" "FACTS"
  "STYLE" ".md"
  "STYLE" " §"
  "RRD-" "FORMAT"
  "DEPENDENCIES" ".md")
set(patterns)
list(LENGTH names n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET names ${i} a)
  list(GET names ${j} b)
  list(APPEND patterns "${a}${b}")
endforeach()

get_filename_component(ROOT "${ROOT}" ABSOLUTE)
find_program(GIT git)
if(GIT AND EXISTS "${ROOT}/.git")
  # Every tracked file, binary ones (the fuzz corpus) included.
  set(args)
  foreach(p IN LISTS patterns)
    list(APPEND args -e "${p}")
  endforeach()
  execute_process(COMMAND "${GIT}" -C "${ROOT}" grep -n -a -F ${args}
                  OUTPUT_VARIABLE hits ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    message(FATAL_ERROR "files point outside the repository (cite core/DESIGN.md or CONTRIBUTING.md):\n${hits}")
  elseif(NOT rc EQUAL 1)
    message(FATAL_ERROR "git grep failed (${rc}): ${err}")
  endif()
  message(STATUS "standalone: no tracked file mentions an outside document")
else()
  # No git checkout (a source tarball): scan the source folders' text files instead.
  file(GLOB_RECURSE files "${ROOT}/*.md" "${ROOT}/CMakeLists.txt" "${ROOT}/*.cmake" "${ROOT}/*.yaml"
       "${ROOT}/*.hpp" "${ROOT}/*.cpp" "${ROOT}/*.h" "${ROOT}/*.cjs" "${ROOT}/*.js" "${ROOT}/*.proto")
  set(bad "")
  foreach(f IN LISTS files)
    string(FIND "${f}" "/build/" in_build)
    if(NOT in_build EQUAL -1)
      continue()
    endif()
    file(READ "${f}" text)
    foreach(p IN LISTS patterns)
      string(FIND "${text}" "${p}" pos)
      if(NOT pos EQUAL -1)
        string(APPEND bad "  ${f}: ${p}\n")
      endif()
    endforeach()
  endforeach()
  if(bad)
    message(FATAL_ERROR "files point outside the repository (cite core/DESIGN.md or CONTRIBUTING.md):\n${bad}")
  endif()
  message(STATUS "standalone: ${CMAKE_CURRENT_LIST_FILE} found no outside document in ${ROOT}")
endif()
