# Checks the dependency direction of README.md's layout table: no folder includes a folder above it.
# Run by ctest (layering_test); by hand: cmake -DROOT=. -P tests/layering_check.cmake
# Ranks, lowest first. A folder may include its own headers and those of lower ranks; app/config may
# also include the `*_params.hpp` value headers of any app folder (plain structs, no app includes).
# A new folder gets a rank here (app/net, app/editor, app/render, app/supervision and app/backends/a1 have theirs).
set(ranks
  "core" 0
  "physics" 1
  "app/config" 2
  "app/rerun" 3
  "app/net" 4
  "app/backends" 5
  "app/nav" 6
  "app/viz" 7
  "app/editor" 8
  "app/render" 8
  "app/supervision" 8
  "app/cli" 9)

function(rank_of path out)
  set(best -1)
  set(best_len 0)
  list(LENGTH ranks n)
  math(EXPR last "${n} - 1")
  foreach(i RANGE 0 ${last} 2)
    math(EXPR j "${i} + 1")
    list(GET ranks ${i} folder)
    list(GET ranks ${j} r)
    string(LENGTH "${folder}" len)
    string(FIND "${path}" "${folder}/" pos)
    if(pos EQUAL 0 AND len GREATER best_len)
      set(best ${r})
      set(best_len ${len})
    endif()
  endforeach()
  set(${out} ${best} PARENT_SCOPE)
endfunction()

get_filename_component(ROOT "${ROOT}" ABSOLUTE)
file(GLOB_RECURSE sources RELATIVE "${ROOT}" "${ROOT}/core/*.hpp" "${ROOT}/core/*.cpp"
     "${ROOT}/physics/*.hpp" "${ROOT}/physics/*.cpp" "${ROOT}/app/*.hpp" "${ROOT}/app/*.cpp")
set(violations "")
foreach(src ${sources})
  rank_of("${src}" from)
  if(from LESS 0)
    string(APPEND violations "\n  ${src}: its folder has no rank in tests/layering_check.cmake")
    continue()
  endif()
  file(STRINGS "${ROOT}/${src}" includes REGEX "^#include \"(core|physics|app)/")
  foreach(line ${includes})
    string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" inc "${line}")
    rank_of("${inc}" to)
    if(to GREATER from)
      if(from EQUAL 2 AND inc MATCHES "^app/.*_params\\.hpp$")
        continue()  # app/config reads and writes every app folder's parameter structs
      endif()
      string(APPEND violations "\n  ${src} includes ${inc}")
    endif()
  endforeach()
endforeach()
if(violations)
  message(FATAL_ERROR "includes against the dependency direction (README.md, layout):${violations}")
endif()
list(LENGTH sources n)
message(STATUS "layering: ${n} files follow the dependency direction")
