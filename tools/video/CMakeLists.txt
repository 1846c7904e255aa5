# A run's video (run.mp4): software rendering of the run folder's CSVs, encoded by ffmpeg. No DDS.
snake_dc_add_library(video SOURCES src/run_video.cpp PRIVATE_LIBS snake_dc::process)
# run.mp4 in 3D (snake_launch --video-3d): the live page's scene in headless Chromium, with the
# npm packages ./run setup installs here (package-lock.json), installed beside the script.
install(FILES render_run_3d.mjs package.json package-lock.json DESTINATION ${CMAKE_INSTALL_DATADIR}/snake_dc/tools/video)
install(DIRECTORY node_modules DESTINATION ${CMAKE_INSTALL_DATADIR}/snake_dc/tools/video OPTIONAL)
