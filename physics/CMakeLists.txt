# The force model (see docs/forces.md): coils, cores, the Ampere and loop methods, force tables,
# permeability calibration. Uses evmc::core (messages, JSON), Eigen for the least-squares fits; no Qt.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

evmc_add_library(physics DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/ampere.cpp src/ampere_kernel.cpp src/ampere_screw.cpp src/solenoid_field.cpp src/ampere_periodic.cpp src/coil.cpp src/coil_file.cpp src/core_model.cpp src/coaxial_annuli.cpp
    src/filament.cpp src/force_model.cpp src/force_table.cpp src/loop_force.cpp src/loop_method.cpp
    src/measurement_groups.cpp
    src/pair_geometry.cpp src/permeability.cpp
  PUBLIC evmc::core
  PRIVATE Eigen3::Eigen Threads::Threads)

# The Ampere kernel: -O3 for the vectorizer, -fno-math-errno so sqrt vectorizes (errno is never
# read), -fopenmp-simd for the `omp simd` reduction (lane-wise partial sums; no OpenMP runtime).
# No -ffast-math: each pair term stays IEEE-exact. ISA: runtime dispatch (target_clones in the
# source), so no -march here and the binary stays portable.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/ampere_kernel.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/ampere_periodic.cpp
  PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-fopenmp-simd")

add_subdirectory(preview)
