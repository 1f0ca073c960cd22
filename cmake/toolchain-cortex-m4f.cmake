# Cortex-M4F bare metal (arm-none-eabi, newlib). Used by the cortex-m4f preset:
#   cmake --preset cortex-m4f && cmake --build --preset cortex-m4f
set(CMAKE_SYSTEM_NAME Generic)  # no OS
set(CMAKE_SYSTEM_PROCESSOR arm)

# C++ needs libstdc++-arm-none-eabi-newlib (headers such as <cstdint>)
# besides gcc-arm-none-eabi and libnewlib-arm-none-eabi.
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)

# Compiler checks cannot link without a startup file and linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Single-precision FPU, hard-float ABI. Sections per function/object let the
# linker drop what a firmware does not use (--gc-sections).
set(_malt_m4 "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb -ffunction-sections -fdata-sections")
set(CMAKE_C_FLAGS_INIT "${_malt_m4}")
set(CMAKE_CXX_FLAGS_INIT "${_malt_m4} -fno-exceptions -fno-rtti")
# newlib-nano for every link; the firmware brings its own startup code.
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=nano.specs -Wl,--gc-sections")
unset(_malt_m4)

# Search programs on the host, libraries and headers in the target tree only.
set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
