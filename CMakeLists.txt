cmake_minimum_required(VERSION 3.25)
project(likeness VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(LIKENESS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LIKENESS_BUILD_TESTS "Build the test suite" ON)
option(LIKENESS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Warnings for the project's own targets only (third-party headers are SYSTEM includes).
# -Wno-missing-field-initializers: Vulkan structs are written `VkFoo info{VK_STRUCTURE_TYPE_FOO}`.
add_library(likeness_warnings INTERFACE)
target_compile_options(likeness_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wno-missing-field-initializers -Werror=return-type)

if(LIKENESS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Vulkan REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(CLI11 REQUIRED)
find_package(glfw3 REQUIRED)
find_package(Threads REQUIRED)

find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(avatar)
add_subdirectory(calib)
add_subdirectory(kiosk)

if(LIKENESS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LIKENESS_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
