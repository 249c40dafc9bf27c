#include "qd/nn/conv_autoencoder.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace ruda {
namespace {

constexpr std::size_t kEncodeChunk = 64;  // samples per parallel chunk when encoding

// Fisher-Yates with the run's generator
void shuffle(std::vector<Eigen::Index>& v, Rng& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.below(i)]);
}

}  // namespace

// The lab fills its ring with 100 before the first errors instead of waiting for it to fill, so
// it also stops in the first window - 1 epochs when their mean error is above 100 (an MSE above
// 18.5 on z-scored features; docs/qd-core.md says so): ruda waits
bool validation_error_has_risen(const std::vector<double>& ring, int epoch) {
  const auto window = static_cast<int>(ring.size());
  if (epoch + 1 < window) return false;
  double mean = 0;
  for (double r : ring) mean += r;
  mean /= window;
  return mean > ring[static_cast<std::size_t>((epoch + 1) % window)];
}

ConvAutoEncoder::ConvAutoEncoder(AutoEncoderConfig config, Rng& rng)
    : config_(config),
      encoder_layers_(0),
      net_(nn::make_autoencoder<float>(config.shape, &encoder_layers_)),
      threads_(config.threads > 0 ? config.threads : omp_get_max_threads()) {
  if (config.batch_size < 1 || config.lanes < 1 || config.max_epochs < 1 || config.patience < 1 ||
      config.window < 1 || config.chunk_rows < 1) {
    throw std::invalid_argument(
        "auto-encoder batch size, lanes, chunk rows, epochs, patience and window must be >= 1");
  }
  if (config.max_rows < 2) throw std::invalid_argument("auto-encoder max_rows must be >= 2");
  // Eigen's own threads would make the summation order depend on the thread count
  Eigen::setNbThreads(1);
  params_.resize(static_cast<Eigen::Index>(net_.parameter_count()));
  net_.initialise(params_.data(), rng);
  adam_m_ = Eigen::VectorXf::Zero(params_.size());
  adam_v_ = Eigen::VectorXf::Zero(params_.size());
  lane_grads_.assign(config.lanes, Eigen::VectorXf::Zero(params_.size()));
  lane_workspaces_.resize(config.lanes);
  packed_.resize(net_.size());
  batch_x_.resize(net_.size());
  batch_dy_.resize(net_.size());
  thread_buffers_.resize(static_cast<std::size_t>(threads_));
  Eigen::Index summed_from = 0;
  const auto add_summed = [&](Eigen::Index end) {
    for (Eigen::Index lo = summed_from; lo < end; lo += kUpdateBlock) {
      summed_blocks_.emplace_back(lo, std::min(end - lo, kUpdateBlock));
    }
  };
  for (std::size_t i = 0; i < net_.size(); ++i) {
    const nn::Layer<float>& layer = net_.layer(i);
    if (layer.packs_weights()) packing_layers_.push_back(i);
    if (layer.batch_gradient_parts() == 0) continue;
    batch_gradient_layers_.push_back(i);
    for (Eigen::Index p = 0; p < layer.batch_gradient_parts(); ++p) {
      batch_gradient_parts_.emplace_back(i, p);
    }
    add_summed(static_cast<Eigen::Index>(net_.offset(i)));
    summed_from = static_cast<Eigen::Index>(net_.offset(i) + layer.parameter_count());
  }
  add_summed(params_.size());
}

void ConvAutoEncoder::set_state(State s) {
  const auto n = params_.size();
  if (s.params.size() != n || s.adam_m.size() != n || s.adam_v.size() != n ||
      (s.scaling.fitted() && s.scaling.mean.size() != input_dimension())) {
    throw std::invalid_argument("auto-encoder state does not match the network's shape");
  }
  params_ = std::move(s.params);
  adam_m_ = std::move(s.adam_m);
  adam_v_ = std::move(s.adam_v);
  adam_t_ = s.adam_t;
  scaling_ = std::move(s.scaling);
  weights_changed();
}

ConvAutoEncoder::Errors ConvAutoEncoder::errors(const RowMatrix& scaled,
                                                const std::vector<Eigen::Index>& rows,
                                                Workspaces& workspaces) const {
  const std::size_t chunks = (rows.size() + kEncodeChunk - 1) / kEncodeChunk;
  std::vector<double> sse(chunks, 0.0), norms(chunks, 0.0);
  workspaces.resize(threads_);
  for (nn::Workspace<float>& ws : workspaces) net_.prepare(ws);
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 1)
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t lo = c * kEncodeChunk, hi = std::min(rows.size(), lo + kEncodeChunk);
    nn::Workspace<float>& ws = workspaces[omp_get_thread_num()];
    columns(scaled, rows, lo, hi, 0, ws.acts[0]);
    net_.run_forward(params_.data(), ws, 0, net_.size());
    sse[c] = (ws.acts.back() - ws.acts[0]).cast<double>().squaredNorm();
    norms[c] = (ws.acts.back() - ws.acts[0]).cast<double>().colwise().norm().sum();
  }
  Errors e;
  for (std::size_t c = 0; c < chunks; ++c) {
    e.mean_squared += sse[c];
    e.mean_row_norm += norms[c];
  }
  const auto n = static_cast<double>(rows.size());
  e.mean_squared /= n * input_dimension();
  e.mean_row_norm /= n;
  return e;
}

double ConvAutoEncoder::train_epoch(const RowMatrix& scaled, const std::vector<Eigen::Index>& order,
                                    nn::TrainingProfile* profile) {
  double sse = 0;
  for (std::size_t b = 0; b < order.size(); b += config_.batch_size) {
    sse += step(scaled, order, b, std::min(order.size(), b + config_.batch_size), profile);
    if (profile) ++profile->steps;
  }
  if (profile) profile->training_flop += net_.training_flops() * static_cast<double>(order.size());
  return sse;
}

ConvAutoEncoder::Errors ConvAutoEncoder::validate(const RowMatrix& scaled,
                                                  const std::vector<Eigen::Index>& rows,
                                                  nn::TrainingProfile* profile) {
  nn::ProfileClock clock(profile != nullptr);
  const Errors e = errors(scaled, rows, pass_workspaces_);
  if (profile) {
    profile->validation_s += clock.lap();
    profile->validation_flop += net_.inference_flops() * static_cast<double>(rows.size());
  }
  return e;
}

TrainingReport ConvAutoEncoder::train(const RowMatrix& observations, Rng& rng,
                                      nn::TrainingProfile* profile) {
  auto t0 = std::chrono::steady_clock::now();
  if (observations.cols() != input_dimension()) {
    throw std::invalid_argument("observation of the wrong size for the auto-encoder");
  }
  if (observations.rows() < 2) throw std::invalid_argument("training needs two observations");
  if (profile) start_profile(*profile);
  weights_changed();
  if (config_.reset_optimiser) {
    adam_m_.setZero();
    adam_v_.setZero();
    adam_t_ = 0;
  }
  scaling_.fit(observations);
  const RowMatrix scaled = scaling_.apply(observations);

  TrainingReport report;
  report.rows = static_cast<int>(observations.rows());
  if (config_.stopping == EarlyStopping::kRisingWindow) {
    train_until_error_rises(scaled, rng, profile, report);
  } else {
    train_with_patience(scaled, rng, profile, report);
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (profile) finish_profile(report, *profile);
  return report;
}

void ConvAutoEncoder::train_until_error_rises(const RowMatrix& scaled, Rng& rng,
                                              nn::TrainingProfile* profile,
                                              TrainingReport& report) {
  const auto n = static_cast<std::size_t>(scaled.rows());
  const std::size_t drawn = std::min(n, static_cast<std::size_t>(config_.max_rows));
  std::vector<Eigen::Index> all(n), train_rows, validation_rows;
  std::iota(all.begin(), all.end(), 0);
  // the lab's split: `drawn` rows at random, floor(75 %) of them trained on above split_above
  const auto draw_split = [&] {
    std::vector<Eigen::Index> order = all;
    shuffle(order, rng);
    order.resize(drawn);
    if (static_cast<int>(drawn) > config_.split_above) {
      const auto n_train = static_cast<std::size_t>(
          std::floor(static_cast<double>(drawn) * (1 - config_.validation_share)));
      train_rows.assign(order.begin(), order.begin() + n_train);
      validation_rows.assign(order.begin() + n_train, order.end());
    } else {
      train_rows = order;
      validation_rows = std::move(order);
    }
  };
  draw_split();
  const double initial_train_error = validate(scaled, train_rows, profile).mean_row_norm;
  const auto window = static_cast<std::size_t>(config_.window);
  std::vector<double> recent(window, 0.0);  // the validation errors, a ring
  for (int epoch = 0; epoch < config_.max_epochs; ++epoch) {
    draw_split();
    const double sse = train_epoch(scaled, train_rows, profile);
    const Errors validation = validate(scaled, validation_rows, profile);
    ++report.epochs;
    report.train_loss = sse / (static_cast<double>(train_rows.size()) * input_dimension());
    report.validation_loss = validation.mean_squared;
    recent[static_cast<std::size_t>(epoch) % window] = validation.mean_row_norm;
    // the training rows' error only when the window has risen: the only time it decides
    if (validation_error_has_risen(recent, epoch) &&
        validate(scaled, train_rows, profile).mean_row_norm < initial_train_error) {
      break;
    }
  }
}

void ConvAutoEncoder::train_with_patience(const RowMatrix& scaled, Rng& rng,
                                          nn::TrainingProfile* profile, TrainingReport& report) {
  const auto n = static_cast<std::size_t>(scaled.rows());
  const bool split = static_cast<int>(n) > config_.split_above;
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXf best_params = params_;
  int stale = 0;
  std::vector<Eigen::Index> all(n);
  std::iota(all.begin(), all.end(), 0);
  for (int epoch = 0; epoch < config_.max_epochs && stale < config_.patience; ++epoch) {
    // this epoch's split and order
    std::vector<Eigen::Index> order = all, validation = all;
    if (split) {
      shuffle(order, rng);
      const auto n_val = static_cast<std::size_t>(std::round(config_.validation_share * n));
      validation.assign(order.begin(), order.begin() + n_val);
      order.erase(order.begin(), order.begin() + n_val);
    }
    shuffle(order, rng);
    const double sse = train_epoch(scaled, order, profile);
    const double train_loss = sse / (static_cast<double>(order.size()) * input_dimension());
    const double val_loss = validate(scaled, validation, profile).mean_squared;
    ++report.epochs;
    if (val_loss < best) {
      best = val_loss;
      best_params = params_;
      report.train_loss = train_loss;
      report.validation_loss = val_loss;
      stale = 0;
    } else {
      ++stale;
    }
  }
  params_ = best_params;
}

void ConvAutoEncoder::start_profile(nn::TrainingProfile& profile) {
  profile = {};
  profile.threads = threads_;
  for (std::size_t i = 0; i < net_.size(); ++i) profile.layers.push_back({net_.layer(i).name()});
  lane_times_.assign(lane_grads_.size(), nn::LayerTimes{});
  for (nn::LayerTimes& t : lane_times_) {
    t.forward_s.assign(net_.size(), 0.0);
    t.backward_s.assign(net_.size(), 0.0);
  }
}

void ConvAutoEncoder::finish_profile(const TrainingReport& report,
                                     nn::TrainingProfile& profile) const {
  for (const nn::LayerTimes& t : lane_times_) {
    for (std::size_t i = 0; i < net_.size(); ++i) {
      profile.layers[i].forward_s += t.forward_s[i];
      profile.layers[i].backward_s += t.backward_s[i];
    }
    profile.lane_other_s += t.other_s;
  }
  profile.epochs = report.epochs;
  profile.total_s = report.seconds;
  profile.other_s = report.seconds - profile.packing_s - profile.lanes_s -
                    profile.batch_gradient_s - profile.gradient_sum_s - profile.optimiser_s -
                    profile.validation_s;
}

RowMatrix ConvAutoEncoder::encode(const RowMatrix& observations) const {
  if (!scaling_.fitted()) throw std::logic_error("auto-encoder used before training");
  const RowMatrix scaled = scaling_.apply(observations);
  const auto n = static_cast<std::size_t>(observations.rows());
  std::vector<Eigen::Index> rows(n);
  std::iota(rows.begin(), rows.end(), 0);
  RowMatrix out(observations.rows(), latent_dimension());
  const std::size_t chunks = (n + kEncodeChunk - 1) / kEncodeChunk;
  // every chunk kEncodeChunk wide (the last padded with zero columns): every product then has
  // the same shape, so each column is computed by the same code path whatever its neighbours
  const int team = static_cast<int>(std::clamp<std::size_t>(chunks, 1, threads_));
  Workspaces workspaces(team);
  for (nn::Workspace<float>& ws : workspaces) net_.prepare(ws);
#pragma omp parallel for num_threads(team) schedule(dynamic, 1)
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t lo = c * kEncodeChunk, hi = std::min(n, lo + kEncodeChunk);
    nn::Workspace<float>& ws = workspaces[omp_get_thread_num()];
    columns(scaled, rows, lo, hi, kEncodeChunk, ws.acts[0]);
    net_.run_forward(params_.data(), ws, 0, encoder_layers_);
    out.middleRows(static_cast<Eigen::Index>(lo), static_cast<Eigen::Index>(hi - lo)) =
        ws.acts[encoder_layers_]
            .leftCols(static_cast<Eigen::Index>(hi - lo))
            .transpose()
            .cast<double>();
  }
  return out;
}

double ConvAutoEncoder::reconstruction_loss(const RowMatrix& observations) const {
  if (!scaling_.fitted()) throw std::logic_error("auto-encoder used before training");
  std::vector<Eigen::Index> rows(static_cast<std::size_t>(observations.rows()));
  std::iota(rows.begin(), rows.end(), 0);
  Workspaces workspaces;
  return errors(scaling_.apply(observations), rows, workspaces).mean_squared;
}

}  // namespace ruda
