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
# tras_lane_units(TARGET W4_SOURCE W8_SOURCE): the x86 flags of the wide units (also used by
# tests/lanes' probes). Eigen holds the lanes' states only (no Eigen arithmetic): its own
# vectorisation off (it refuses -mavx512f without -mfma) and its static alignment that of the
# baseline, so the double types these units share with the others keep their layout.
# -Wno-maybe-uninitialized: GCC 12's AVX2/AVX-512F intrinsics start from _mm*_undefined_*()
# sources (gathers, conversions, roundscale), which its middle end then reports when inlined.
function(tras_lane_units target w4 w8)
  if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
    return()
  endif()
  target_compile_definitions(${target} PRIVATE TRAS_LANES_X86=1)
  set(eigen_as_baseline "EIGEN_DONT_VECTORIZE;EIGEN_MAX_STATIC_ALIGN_BYTES=16")
  set_source_files_properties(${w4} PROPERTIES COMPILE_OPTIONS "-mavx2;-Wno-maybe-uninitialized"
                              COMPILE_DEFINITIONS "${eigen_as_baseline}")
  set_source_files_properties(${w8} PROPERTIES COMPILE_OPTIONS "-mavx512f;-Wno-maybe-uninitialized"
                              COMPILE_DEFINITIONS "${eigen_as_baseline}")
endfunction()
tras_lane_units(tras_lanes kernel_w4.cpp kernel_w8.cpp)
