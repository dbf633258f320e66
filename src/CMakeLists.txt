# One folder per room (see README "Layout"); each defines one library target tras_<room>.
foreach(room util model runtime_c runtime metrics sim lanes config control results engine cluster identify excite export report rig cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()
