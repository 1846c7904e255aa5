# ROS 2 wire-compatible interfaces, generated at build time with `fastddsgen -typeros2`.
# Output layout mirrors rosidl (<pkg>/<msg|srv>/<Name>.h) because fastddsgen writes includes of
# other IDL files that way. One fastddsgen run per folder keeps the JVM start-ups to a handful.

find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

file(GLOB_RECURSE SNAKE_DC_IDL_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.idl)
list(SORT SNAKE_DC_IDL_FILES)

set(gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(all_sources)
set(all_idl_abs)
foreach(idl IN LISTS SNAKE_DC_IDL_FILES)
  list(APPEND all_idl_abs ${CMAKE_CURRENT_SOURCE_DIR}/${idl})
  get_filename_component(dir ${idl} DIRECTORY)
  list(APPEND idl_dirs ${dir})
endforeach()
list(REMOVE_DUPLICATES idl_dirs)

foreach(dir IN LISTS idl_dirs)
  set(group_idl)
  set(group_out)
  foreach(idl IN LISTS SNAKE_DC_IDL_FILES)
    get_filename_component(idl_dir ${idl} DIRECTORY)
    if(idl_dir STREQUAL dir)
      get_filename_component(name ${idl} NAME_WE)
      list(APPEND group_idl ${CMAKE_CURRENT_SOURCE_DIR}/${idl})
      foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx)
        list(APPEND group_out ${gen_root}/${dir}/${name}${suffix})
      endforeach()
    endif()
  endforeach()
  add_custom_command(
    OUTPUT ${group_out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_root}/${dir}
    COMMAND ${FASTDDSGEN_EXECUTABLE} -typeros2 -replace -cs
            -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${gen_root}/${dir} ${group_idl} > /dev/null
    # Includes of other IDL files depend on all of them (a changed Time.idl regenerates Header).
    DEPENDS ${all_idl_abs}
    COMMENT "fastddsgen -typeros2 ${dir}"
    VERBATIM)
  foreach(f IN LISTS group_out)
    if(f MATCHES "\\.cxx$")
      list(APPEND all_sources ${f})
    endif()
  endforeach()
endforeach()

# Message definitions for recordings (MCAP `ros2msg` schemas), from the same IDL files.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(definitions_cpp ${gen_root}/snake_dc/interfaces/message_definitions.cpp)
add_custom_command(
  OUTPUT ${definitions_cpp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_root}/snake_dc/interfaces
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/ros2_message_definitions.py ${definitions_cpp}
          ${CMAKE_CURRENT_SOURCE_DIR} ${all_idl_abs}
  DEPENDS ${all_idl_abs} ${CMAKE_CURRENT_SOURCE_DIR}/ros2_message_definitions.py
  COMMENT "ROS 2 message definitions from the IDL"
  VERBATIM)
list(APPEND all_sources ${definitions_cpp})

add_library(snake_dc_interfaces SHARED ${all_sources})
add_library(snake_dc::interfaces ALIAS snake_dc_interfaces)
set_target_properties(snake_dc_interfaces PROPERTIES
  EXPORT_NAME interfaces
  OUTPUT_NAME snake_dc_interfaces
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(snake_dc_interfaces PUBLIC
  $<BUILD_INTERFACE:${gen_root}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/snake_dc/interfaces>)
target_link_libraries(snake_dc_interfaces PUBLIC fastrtps fastcdr)
# Generated code is not ours to fix: no project warnings on it.
target_compile_options(snake_dc_interfaces PRIVATE -w)

install(TARGETS snake_dc_interfaces EXPORT snake_dcTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir IN LISTS idl_dirs)
  install(DIRECTORY ${gen_root}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/snake_dc/interfaces/${dir}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES include/snake_dc/interfaces/message_definitions.hpp include/snake_dc/interfaces/traverse_action.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/snake_dc/interfaces/snake_dc/interfaces)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/snake_dc/idl
        FILES_MATCHING PATTERN "*.idl")
