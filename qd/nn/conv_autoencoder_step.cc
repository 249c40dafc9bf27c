// ConvAutoEncoder's training step: one Adam step over a mini-batch, its rows through the lanes
// in chunks of equal sizes, the Linear layers' weight gradients over each chunk, the lanes'
// gradients summed in lane order (results independent of the thread count).
#include <omp.h>

#include <algorithm>

#include "qd/nn/conv_autoencoder.h"

namespace ruda {

void ConvAutoEncoder::columns(const RowMatrix& scaled, const std::vector<Eigen::Index>& rows,
                              std::size_t begin, std::size_t end, Eigen::Index width, Mat& x) {
  const auto n = static_cast<Eigen::Index>(end - begin);
  x.resize(scaled.cols(), std::max(width, n));
  for (Eigen::Index i = 0; i < n; ++i) {
    x.col(i) = scaled.row(rows[begin + static_cast<std::size_t>(i)]).transpose().cast<float>();
  }
  x.rightCols(x.cols() - n).setZero();
}

void ConvAutoEncoder::prepare_lanes(std::size_t widest) {
  for (std::size_t i : batch_gradient_layers_) {
    const auto cols = static_cast<Eigen::Index>(widest);
    if (batch_x_[i].cols() != cols) {
      batch_x_[i].resize(net_.layer(i).input_size(), cols);
      batch_dy_[i].resize(net_.layer(i).output_size(), cols);
    }
  }
  for (int lane = 0; lane < config_.lanes; ++lane) {
    nn::Workspace<float>& ws = lane_workspaces_[lane];
    net_.prepare(ws);  // again: the pointers into this object do not survive copying it
    for (std::size_t i : packing_layers_) ws.scratch[i].packed = &packed_[i];
    for (std::size_t i : batch_gradient_layers_) {
      ws.scratch[i].batch_x = &batch_x_[i];
      ws.scratch[i].batch_dy = &batch_dy_[i];
    }
  }
}

double ConvAutoEncoder::lane_slice(const RowMatrix& scaled, const std::vector<Eigen::Index>& order,
                                   std::size_t begin, std::size_t from, std::size_t lo,
                                   std::size_t hi, int lane, bool first_chunk, float grad_scale,
                                   nn::LayerTimes* times) {
  const std::size_t layers = net_.size();
  nn::Workspace<float>& ws = lane_workspaces_[lane];
  for (std::size_t i : batch_gradient_layers_) {
    ws.scratch[i].batch_column = static_cast<Eigen::Index>(lo - from);
  }
  nn::ProfileClock own(times != nullptr);
  columns(scaled, order, begin + lo, begin + hi, 0, ws.acts[0]);
  if (times) times->other_s += own.lap();
  net_.run_forward(params_.data(), ws, 0, layers, times);
  if (times) own.lap();
  ws.grad = ws.acts[layers] - ws.acts[0];
  const double sse = ws.grad.cast<double>().squaredNorm();
  ws.grad *= grad_scale;
  if (times) times->other_s += own.lap();
  // the first chunk sets the lane's gradient, the others add to it
  net_.run_backward(params_.data(), ws, lane_grads_[lane].data(), first_chunk, times);
  return sse;
}

double ConvAutoEncoder::step(const RowMatrix& scaled, const std::vector<Eigen::Index>& order,
                             std::size_t begin, std::size_t end, nn::TrainingProfile* profile) {
  const std::size_t n = end - begin;
  const int lanes = config_.lanes;
  const float grad_scale = 2.0f / static_cast<float>(n * input_dimension());
  std::vector<double> lane_sse(lanes, 0.0);
  // a batch of more than chunk_rows rows goes through the lanes in chunks of as equal sizes as
  // may be, each lane adding its slice of every chunk to its gradient, and the Linear layers
  // adding the chunk's terms of theirs: the lanes' buffers stay the size of a chunk's slice,
  // and the Linear layers' inputs and dL/dy the size of a chunk (a whole batch's slices of
  // thousands of samples spill out of the caches; its Linear inputs, hundreds of MB, out of
  // every cache)
  const auto chunk = static_cast<std::size_t>(config_.chunk_rows);
  const std::size_t chunks = (n + chunk - 1) / chunk;
  const std::size_t widest = (n + chunks - 1) / chunks;

  // the weights packed once for the lanes' products (as wide as the narrowest lane), then the
  // gradients of fixed slices, in parallel
  const auto width = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(n / chunks / lanes));
  prepare_lanes(widest);
  const auto parts = static_cast<std::ptrdiff_t>(batch_gradient_parts_.size());
  nn::ProfileClock clock(profile != nullptr);
#pragma omp parallel num_threads(threads_)
  {
#pragma omp for schedule(dynamic, 1)
    for (std::size_t k = 0; k < packing_layers_.size(); ++k) {
      const std::size_t i = packing_layers_[k];
      net_.layer(i).pack_weights(params_.data() + net_.offset(i), width, packed_[i]);
    }
#pragma omp master
    if (profile) profile->packing_s += clock.lap();
    for (std::size_t c = 0; c < chunks; ++c) {
      const std::size_t from = n * c / chunks, m = n * (c + 1) / chunks - from;
#pragma omp for schedule(static)
      for (int lane = 0; lane < lanes; ++lane) {
        const std::size_t lo = from + m * lane / lanes, hi = from + m * (lane + 1) / lanes;
        if (lo == hi) {
          if (c == 0) lane_grads_[lane].setZero();
          continue;
        }
        const double sse = lane_slice(scaled, order, begin, from, lo, hi, lane, c == 0, grad_scale,
                                      profile ? &lane_times_[lane] : nullptr);
        lane_sse[lane] = c == 0 ? sse : lane_sse[lane] + sse;
      }
      // then the chunk's terms of the Linear layers' weight gradients, set by the first chunk
#pragma omp master
      if (profile) profile->lanes_s += clock.lap();
#pragma omp for schedule(dynamic, 1)
      for (std::ptrdiff_t k = 0; k < parts; ++k) {
        const auto [i, part] = batch_gradient_parts_[static_cast<std::size_t>(k)];
        net_.layer(i).batch_gradient(
            batch_x_[i], batch_dy_[i], static_cast<Eigen::Index>(m), part,
            lane_grads_[0].data() + net_.offset(i),
            &thread_buffers_[static_cast<std::size_t>(omp_get_thread_num())], c > 0);
      }
#pragma omp master
      if (profile) profile->batch_gradient_s += clock.lap();
    }
  }
  sum_lane_gradients();
  if (profile) profile->gradient_sum_s += clock.lap();
  adam_update();
  if (profile) profile->optimiser_s += clock.lap();

  double sse = 0;
  for (double s : lane_sse) sse += s;
  return sse;
}

void ConvAutoEncoder::sum_lane_gradients() {
  const auto blocks = static_cast<std::ptrdiff_t>(summed_blocks_.size());
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::ptrdiff_t b = 0; b < blocks; ++b) {
    const auto [lo, len] = summed_blocks_[static_cast<std::size_t>(b)];
    auto g = lane_grads_[0].segment(lo, len);
    for (std::size_t lane = 1; lane < lane_grads_.size(); ++lane) {
      g += lane_grads_[lane].segment(lo, len);
    }
  }
}

void ConvAutoEncoder::adam_update() {
  ++adam_t_;
  const float b1 = static_cast<float>(config_.beta1), b2 = static_cast<float>(config_.beta2);
  const double c1 = 1 - std::pow(config_.beta1, static_cast<double>(adam_t_));
  const double c2 = 1 - std::pow(config_.beta2, static_cast<double>(adam_t_));
  const float lr = static_cast<float>(config_.learning_rate * std::sqrt(c2) / c1);
  const float eps = static_cast<float>(config_.adam_epsilon * std::sqrt(c2));
  const auto size = params_.size();
  const Eigen::Index blocks = (size + kUpdateBlock - 1) / kUpdateBlock;
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (Eigen::Index b = 0; b < blocks; ++b) {
    const Eigen::Index lo = b * kUpdateBlock, len = std::min(size - lo, kUpdateBlock);
    const auto g = lane_grads_[0].segment(lo, len);
    auto m = adam_m_.segment(lo, len);
    auto v = adam_v_.segment(lo, len);
    m = b1 * m + (1 - b1) * g;
    v = b2 * v + (1 - b2) * g.cwiseProduct(g);
    params_.segment(lo, len).array() -= lr * m.array() / (v.array().sqrt() + eps);
  }
}

}  // namespace ruda
