# Warning flags as an INTERFACE target: every yuz library links it, third-party code does not.
add_library(yuz_warnings INTERFACE)
target_compile_options(yuz_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wcast-align -Woverloaded-virtual -Wimplicit-fallthrough>)
add_library(yuz::warnings ALIAS yuz_warnings)

# yuz_add_module(NAME SOURCES ... DEPS ...): one static library per folder under src/.
function(yuz_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(yuz_${name} STATIC ${M_SOURCES})
  add_library(yuz::${name} ALIAS yuz_${name})
  target_include_directories(yuz_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(yuz_${name} PUBLIC ${M_DEPS} PRIVATE yuz::warnings)
endfunction()
