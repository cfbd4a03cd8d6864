# Cross-compiling the onboard half for aarch64 (Debian crossbuild-essential-arm64).
# Libraries come from multi-arch ':arm64' -dev packages under the host's
# /usr (lib/aarch64-linux-gnu); tests run under qemu-aarch64-static.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

# Headers-only and arch-independent packages (Eigen, CLI11) live in /usr too,
# so search the host prefix for packages and headers but only aarch64 libraries.
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
set(CMAKE_PREFIX_PATH /usr/lib/aarch64-linux-gnu/cmake)

# No `-L /usr/aarch64-linux-gnu`: with that sysroot's loader, threads hang at
# creation under qemu-user 7.2 here. Without it qemu takes the multi-arch
# loader and libraries (/lib/aarch64-linux-gnu, libc6:arm64), which work.
set(CMAKE_CROSSCOMPILING_EMULATOR /usr/bin/qemu-aarch64-static)
