# every dependency comes from the system (Debian packages); nothing is downloaded.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(Threads REQUIRED)

# ODE must be built in double precision: dReal is what the physics layer exchanges with it.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_INCLUDES ${ODE_INCLUDE_DIRS})
check_cxx_source_compiles([=[
#include <ode/ode.h>
static_assert(sizeof(dReal) == sizeof(double), "ODE is not double precision");
int main() { return 0; }
]=] PLAYFUL_ODE_IS_DOUBLE)
unset(CMAKE_REQUIRED_INCLUDES)
if(NOT PLAYFUL_ODE_IS_DOUBLE)
  message(FATAL_ERROR "playful needs ODE built in double precision (Debian's libode-dev is)")
endif()

# the EGL backend is optional: off when its library is missing.
if(PLAYFUL_WITH_EGL)
  pkg_check_modules(EGL IMPORTED_TARGET egl)
  if(NOT EGL_FOUND)
    message(STATUS "playful: EGL not found, the EGL render backend is not built")
    set(PLAYFUL_WITH_EGL OFF)
  endif()
endif()
