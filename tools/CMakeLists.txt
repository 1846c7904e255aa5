add_subdirectory(bag)
add_subdirectory(video)
add_subdirectory(security)
snake_dc_add_program(snakectl SOURCES snakectl/snakectl.cpp snakectl/graph_commands.cpp snakectl/message_printers.cpp snakectl/security_keystore.cpp snakectl/param_commands.cpp snakectl/bag_play.cpp
  snakectl/teleop_keyboard.cpp snakectl/action_commands.cpp snakectl/hebi_commands.cpp
  LIBS snake_dc::runtime snake_dc::bag snake_dc::yaml snake_dc::security)
if(SNAKE_DC_HAVE_HEBI)
  target_link_libraries(snakectl PRIVATE snake_dc::hal_hebi)
endif()

if(SNAKE_DC_BUILD_SIM)
  add_subdirectory(launch)
  add_subdirectory(experiment)
  install(PROGRAMS plot_run.py plot_experiment.py DESTINATION ${CMAKE_INSTALL_DATADIR}/snake_dc/tools)
endif()
