# ralign_add_library(<name> <sources>...) makes the library ralign_<name>
# with its alias ralign::<name> (the name find_package(ralign) users see),
# public headers from the calling folder's include/, and its install rules
# (library into the exported ralignTargets set, headers as they are laid out).
function(ralign_add_library name)
  set(target ralign_${name})
  add_library(${target} ${ARGN})
  add_library(ralign::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${target} EXPORT ralignTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
