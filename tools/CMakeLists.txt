add_executable(snakectl snakectl/snakectl.cpp snakectl/message_printers.cpp)
target_link_libraries(snakectl PRIVATE snake_dc::runtime snake_dc::warnings)
install(TARGETS snakectl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
