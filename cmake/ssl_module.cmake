# One CMake target a library module (docs/ARCHITECTURE.md), so that the build enforces which module
# may use which.
#
# ssl_module(NAME SOURCES ... [USES module...] [LINK target...] [PRIVATE_LINK target...])
# makes the object library ssl_NAME from lib/NAME/. Its headers are reachable as
# "ssltool/NAME/x.hpp" through an include root of its own, build/include/NAME/, which holds one
# link: ssltool/NAME -> lib/NAME. A module sees its own root and those of the modules it USES (and
# theirs, transitively), nothing else: an include of a module it may not use is "file not found".
# The shared library (lib/CMakeLists.txt) aggregates the objects of every module.

# The include root of module NAME, made at configure time: <root>/ssltool/NAME -> lib/NAME.
function(ssl_module_include_root name out_var)
  set(root ${PROJECT_BINARY_DIR}/include/${name})
  file(MAKE_DIRECTORY ${root}/ssltool)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/lib/${name} ${root}/ssltool/${name} SYMBOLIC)
  set(${out_var} ${root} PARENT_SCOPE)
endfunction()

function(ssl_module name)
  cmake_parse_arguments(M "" "" "SOURCES;USES;LINK;PRIVATE_LINK" ${ARGN})
  set(target ssl_${name})
  set(sources "")
  foreach(source IN LISTS M_SOURCES)
    if(NOT IS_ABSOLUTE ${source})
      set(source ${PROJECT_SOURCE_DIR}/lib/${name}/${source})
    endif()
    list(APPEND sources ${source})
  endforeach()
  add_library(${target} OBJECT ${sources})
  ssl_module_include_root(${name} root)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>)
  # __FILE__ (internal assertions) names the source file, not its path through the include root.
  target_compile_options(${target} PUBLIC
    $<$<COMPILE_LANGUAGE:CXX>:-fmacro-prefix-map=${root}/ssltool=${PROJECT_SOURCE_DIR}/lib>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  foreach(used IN LISTS M_USES)
    if(NOT TARGET ssl_${used})
      message(FATAL_ERROR "module ${name} uses ${used}, which is not declared before it")
    endif()
    target_link_libraries(${target} PUBLIC ssl_${used})
  endforeach()
  target_link_libraries(${target} PUBLIC ${M_LINK} PRIVATE ssl_warnings ${M_PRIVATE_LINK})
  set_property(GLOBAL APPEND PROPERTY SSL_MODULE_TARGETS ${target})
endfunction()

