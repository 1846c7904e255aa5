# Foxglove bridge component: the system live in Foxglove (WebSocket protocol v1) and in the page
# it serves (www/). Boost.Beast (libboost-dev) for the sockets.
find_package(Boost 1.74 REQUIRED)
snake_dc_add_library(foxglove_bridge
  SOURCES src/foxglove_protocol.cpp src/websocket_server.cpp src/parameter_bridge.cpp
          src/foxglove_bridge_settings.cpp src/foxglove_bridge_component.cpp
  PUBLIC_LIBS snake_dc::runtime nlohmann_json::nlohmann_json
  PRIVATE_LIBS Boost::boost)
target_compile_definitions(snake_dc_foxglove_bridge PRIVATE
  SNAKE_DC_FOXGLOVE_WWW_DIR="${CMAKE_CURRENT_SOURCE_DIR}/www")
snake_dc_add_component_executable(snake_foxglove_bridge src/foxglove_bridge_main.cpp snake_dc::foxglove_bridge)
# The page and the JavaScript it imports (npm ci, www/package-lock.json), served from the install.
install(FILES www/index.html
  DESTINATION ${CMAKE_INSTALL_DATADIR}/snake_dc/www)
