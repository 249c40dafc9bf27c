add_library(ruda_qd STATIC
  archive.cc
  container_size_control.cc
  descriptor_normalisation.cc
  descriptor_source.cc
  conv_autoencoder.cc
  encoder.cc
  metric.cc
  pca_encoder.cc
  qd_loop.cc
  relevance.cc
  variation.cc
)
target_include_directories(ruda_qd PUBLIC ${CMAKE_SOURCE_DIR})
# qd/ never sees MuJoCo: Eigen and OpenMP only
target_link_libraries(ruda_qd PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

