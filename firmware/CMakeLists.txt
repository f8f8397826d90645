# The robot's side, built for the host (tests). The Cortex-M4F image (SSL_FIRMWARE_ARM) comes with the
# flash issue. Freestanding C++: no exceptions, no RTTI, no heap, nothing from lib/.
add_library(ssl_firmware STATIC src/yaw_correction.cpp src/angle_planner.cpp src/velocity_pid.cpp src/sha2.cpp src/ed25519.cpp)
add_library(ssl::firmware ALIAS ssl_firmware)
target_include_directories(ssl_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(ssl_firmware PUBLIC cxx_std_20)
target_compile_options(ssl_firmware PRIVATE -fno-exceptions -fno-rtti)
target_link_libraries(ssl_firmware PRIVATE ssl_warnings)
# The shared ssl library (lib/) links it in: the simulation runs the robot's own planner and PID.
set_target_properties(ssl_firmware PROPERTIES POSITION_INDEPENDENT_CODE ON)
