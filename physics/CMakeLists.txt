# The force model (see docs/forces.md). Uses evmc::core (messages, JSON), Eigen for the
# least-squares fits; no Qt.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

file(GLOB EVMC_PHYSICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(evmc_physics STATIC ${EVMC_PHYSICS_SOURCES})
target_include_directories(evmc_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(evmc_physics PUBLIC evmc::core PRIVATE Eigen3::Eigen Threads::Threads)
add_library(evmc::physics ALIAS evmc_physics)

# The Ampere kernel: -O3 for the vectorizer, -fno-math-errno so sqrt vectorizes (errno is never
# read), -fopenmp-simd for the `omp simd` reduction (lane-wise partial sums; no OpenMP runtime).
# No -ffast-math: each pair term stays IEEE-exact. ISA: runtime dispatch (target_clones in the
# source), so no -march here and the binary stays portable.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/ampere_kernel.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/ampere_periodic.cpp
  PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-fopenmp-simd")
