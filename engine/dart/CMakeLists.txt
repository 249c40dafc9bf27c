# the DART backend (dart_backend.h): the client (loader and evaluator) in every build; the
# backend itself a module loaded with dlopen, libruda_dart.so beside the binary (lib/ruda/ once
# installed), built for baseline x86-64 with Eigen's alignment as libdart has it, symbols hidden
# but its entry. without DART 6.12 (RUDA_DART=OFF, or AUTO and not found) dart_stub.cc stands in
# for the loader and ruda compare refuses
if(NOT RUDA_DART STREQUAL "OFF")
  find_package(DART 6.12 QUIET CONFIG COMPONENTS dart collision-ode collision-bullet)
endif()
ruda_optional_part(DART "${DART_FOUND}"
  "libdart-dev, libdart-external-ikfast-dev, libdart-collision-ode-dev and libdart-collision-bullet-dev")

add_library(ruda_dart_client STATIC dart_evaluator.cc)
target_link_libraries(ruda_dart_client PUBLIC ruda_engine)
if(RUDA_DART_BUILT)
  target_sources(ruda_dart_client PRIVATE dart_loader.cc)
  target_link_libraries(ruda_dart_client PUBLIC ${CMAKE_DL_LIBS})
  add_library(ruda_dart MODULE dart_model.cc dart_simulator.cc dart_translation.cc ../servo.cc
                               ../hexapod.cc ../contact_rule.cc ../contact_pairs.cc)
  target_compile_options(ruda_dart PRIVATE -march=x86-64 -mtune=generic -fvisibility=hidden
                                           -fvisibility-inlines-hidden)
  target_compile_definitions(ruda_dart PRIVATE EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1)
  target_include_directories(ruda_dart PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(ruda_dart PRIVATE mujoco::mujoco dart dart-collision-ode dart-collision-bullet)
  set_target_properties(ruda_dart PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  add_dependencies(ruda_dart_client ruda_dart)
  install(TARGETS ruda_dart LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/ruda)
else()
  target_sources(ruda_dart_client PRIVATE dart_stub.cc)
endif()
