# Foxglove bridge component: the system live in Foxglove (WebSocket protocol v1) and in the page
# it serves (www/). Boost.Beast (libboost-dev) for the sockets.
find_package(Boost 1.74 REQUIRED)

# The page: www/src/app.js bundled with its npm packages (three.js, Foxglove's ws-protocol client
# and CDR reader, pinned in www/package-lock.json, installed by ./run setup) by esbuild into
# <build>/www beside index.html; served from there or the install (the gait library it lists comes
# from the bridge's /api/config/, the file the controller's gait_file names).
set(www_out ${CMAKE_CURRENT_BINARY_DIR}/www)
set(esbuild ${CMAKE_CURRENT_SOURCE_DIR}/www/node_modules/.bin/esbuild)
if(NOT EXISTS ${esbuild})
  message(FATAL_ERROR "the live page's npm packages are not installed: run ./run setup "
                      "(npm ci in components/foxglove_bridge/www)")
endif()
add_custom_command(OUTPUT ${www_out}/app.js
  COMMAND ${esbuild} ${CMAKE_CURRENT_SOURCE_DIR}/www/src/app.js --bundle --format=esm --minify
          --log-level=warning --outfile=${www_out}/app.js
  DEPENDS www/src/app.js www/src/scene.js www/package-lock.json
  COMMENT "Bundling the live page (esbuild)")
# render.js + render.html: the same scene drawing a recording frame by frame (the 3D run.mp4,
# tools/video/render_run_3d.mjs).
add_custom_command(OUTPUT ${www_out}/render.js
  COMMAND ${esbuild} ${CMAKE_CURRENT_SOURCE_DIR}/www/src/render.js --bundle --format=esm --minify
          --log-level=warning --outfile=${www_out}/render.js
  DEPENDS www/src/render.js www/src/scene.js www/package-lock.json
  COMMENT "Bundling the 3D run video's page (esbuild)")
add_custom_command(OUTPUT ${www_out}/index.html ${www_out}/render.html
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/www/index.html ${www_out}/index.html
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/www/render.html ${www_out}/render.html
  DEPENDS www/index.html www/render.html)
add_custom_target(foxglove_page ALL DEPENDS ${www_out}/app.js ${www_out}/render.js ${www_out}/index.html
                                            ${www_out}/render.html)
install(DIRECTORY ${www_out}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/snake_dc/www)

snake_dc_add_library(foxglove_bridge
  SOURCES src/foxglove_protocol.cpp src/websocket_server.cpp src/parameter_bridge.cpp
          src/foxglove_bridge_settings.cpp src/foxglove_bridge_component.cpp src/foxglove_bridge.cpp src/client_topics.cpp
  PUBLIC_LIBS snake_dc::runtime nlohmann_json::nlohmann_json
  PRIVATE_LIBS Boost::boost)
target_compile_definitions(snake_dc_foxglove_bridge PRIVATE SNAKE_DC_FOXGLOVE_WWW_DIR="${www_out}")
add_dependencies(snake_dc_foxglove_bridge foxglove_page)
snake_dc_add_component_executable(snake_foxglove_bridge src/foxglove_bridge_main.cpp snake_dc::foxglove_bridge)
