# SIMD lanes: the lane scalar type and the lane closed loop, one kernel per width, each in its
# own translation unit with its own instruction set (chosen at run time: lanes/dispatch.cpp).
# -ffp-contract=off everywhere: an FMA contraction would change the bits of a lane.
find_package(xsimd QUIET)
add_library(tras_lanes STATIC dispatch.cpp kernel_w2.cpp kernel_w4.cpp kernel_w8.cpp)
target_include_directories(tras_lanes PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tras_lanes PUBLIC tras_model tras_sim PRIVATE tras_warnings)
if(TARGET xsimd)  # its headers only (the target's link interface names xtl, not needed here)
  get_target_property(_xsimd_inc xsimd INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(tras_lanes SYSTEM PUBLIC ${_xsimd_inc})
endif()
target_compile_options(tras_lanes PRIVATE -ffp-contract=off)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  target_compile_definitions(tras_lanes PRIVATE TRAS_LANES_X86=1)
  # Eigen holds the lanes' states only (no Eigen arithmetic): its own vectorisation off (it
  # refuses -mavx512f without -mfma) and its static alignment that of the baseline, so the
  # double types these units share with the others keep their layout.
  set(_eigen_as_baseline "EIGEN_DONT_VECTORIZE;EIGEN_MAX_STATIC_ALIGN_BYTES=16")
  # -Wno-maybe-uninitialized: GCC 12's AVX2/AVX-512F intrinsics start from _mm*_undefined_*()
  # sources (gathers, conversions, roundscale), which its middle end then reports when inlined.
  set(_intrinsics_quiet "-Wno-maybe-uninitialized")
  set_source_files_properties(kernel_w4.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;${_intrinsics_quiet}"
                              COMPILE_DEFINITIONS "${_eigen_as_baseline}")
  set_source_files_properties(kernel_w8.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;${_intrinsics_quiet}"
                              COMPILE_DEFINITIONS "${_eigen_as_baseline}")
endif()
