# snake_dc_add_library(<name> SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# A project library: target snake_dc_<name>, alias snake_dc::<name>, public headers in ./include,
# project warnings, installed and exported in snake_dcTargets.
function(snake_dc_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(target snake_dc_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(snake_dc::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS} snake_dc::warnings)
  install(TARGETS ${target} EXPORT snake_dcTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# snake_dc_add_program(<exe> SOURCES ... LIBS ...): an installed executable (built into bin/, like
# every executable: CMAKE_RUNTIME_OUTPUT_DIRECTORY).
function(snake_dc_add_program exe)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${exe} ${ARG_SOURCES})
  target_link_libraries(${exe} PRIVATE ${ARG_LIBS} snake_dc::warnings)
  install(TARGETS ${exe} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# snake_dc_add_component_executable(<exe> <source> <library>): a component's own process.
function(snake_dc_add_component_executable exe source library)
  snake_dc_add_program(${exe} SOURCES ${source} LIBS ${library})
endfunction()
