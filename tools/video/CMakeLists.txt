# A run's video (run.mp4): software rendering of the run folder's CSVs, encoded by ffmpeg. No DDS.
snake_dc_add_library(video SOURCES src/run_video.cpp PRIVATE_LIBS snake_dc::process)
