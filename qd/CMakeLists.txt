# qd/: archive, metrics, variation, selection, encoders and the QD loop; qd/nn/ the auto-encoder,
# an encoder (encoder.h) built on a small network of its own. qd/ never sees MuJoCo: Eigen and
# OpenMP, and from engine/ only the foundation every room shares (engine/util: the genome type)
add_library(ruda_qd STATIC
  archive.cc
  container_size_control.cc
  descriptor_normalisation.cc
  descriptor_source.cc
  encoder.cc
  distance_metric.cc
  pca_encoder.cc
  qd_loop.cc
  qd_metrics.cc
  relevance.cc
  variation.cc
)
target_include_directories(ruda_qd PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ruda_qd PUBLIC ruda_util Eigen3::Eigen OpenMP::OpenMP_CXX)

add_library(ruda_nn STATIC nn/conv_autoencoder.cc nn/conv_autoencoder_step.cc
                           nn/training_profile.cc)
target_link_libraries(ruda_nn PUBLIC ruda_qd)

# the five variants, assembled from the parts above (variants.h)
add_library(ruda_variants STATIC variants.cc)
target_link_libraries(ruda_variants PUBLIC ruda_nn)
