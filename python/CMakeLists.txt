# python/: the `ruda` package. _ruda is the pybind11 module (the engine, the hand-coded
# descriptors and task scores, the variants' table); ruda/ wraps it in Python (Engine's default
# model, load_run).
# The package is assembled in the build tree, <build>/python/ruda/, importable with
# PYTHONPATH=<build>/python; pyproject.toml builds a wheel from the same targets (scikit-build-core)
# NO_EXTRAS: no link-time optimisation of the module (the libraries it links are not LTO objects,
# and gcc 12 warns falsely under it)
pybind11_add_module(_ruda MODULE NO_EXTRAS
  module.cc
  descriptors_binding.cc
  engine_binding.cc
  result_arrays.cc
  variants_binding.cc
)
target_include_directories(_ruda PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(_ruda PRIVATE ruda_hexapod ruda_variants)
set(ruda_python_package ${CMAKE_CURRENT_BINARY_DIR}/ruda)
set_target_properties(_ruda PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ruda_python_package})

# the pure-Python files beside the module, copied again whenever they change
set(ruda_python_sources __init__.py run_folder.py)
set(ruda_python_copies)
foreach(file ${ruda_python_sources})
  add_custom_command(OUTPUT ${ruda_python_package}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/ruda/${file}
                             ${ruda_python_package}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ruda/${file})
  list(APPEND ruda_python_copies ${ruda_python_package}/${file})
endforeach()
add_custom_target(ruda_python_files ALL DEPENDS ${ruda_python_copies})
add_dependencies(_ruda ruda_python_files)

# a wheel (pip install ., scikit-build-core installs the "python" component): the package and the
# model it loads by default
foreach(file ${ruda_python_sources})
  install(FILES ruda/${file} DESTINATION ruda COMPONENT python EXCLUDE_FROM_ALL)
endforeach()
install(TARGETS _ruda LIBRARY DESTINATION ruda COMPONENT python EXCLUDE_FROM_ALL)
install(FILES ${CMAKE_SOURCE_DIR}/models/hexapod.xml DESTINATION ruda/models COMPONENT python
        EXCLUDE_FROM_ALL)
