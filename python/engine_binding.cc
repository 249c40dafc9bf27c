// ruda.Engine: a model and its BatchEvaluator, evaluating numpy batches of genomes exactly as
// `ruda eval` does (tools/eval_command.cc: the same evaluator, submit and next).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <mutex>
#include <optional>
#include <string>

#include "engine/batch_evaluator.h"
#include "engine/controller.h"
#include "engine/mujoco_model.h"
#include "engine/random_genomes.h"
#include "python/bindings.h"
#include "python/result_arrays.h"

namespace py = pybind11;

namespace ruda::python {
namespace {

constexpr int kMaxThreads = 1024;  // as ruda's --threads (tools/command_options.cc)

// the rows of a float64 array of shape (N, 308), any strides; TypeError for anything but a
// float64 ndarray, ValueError for another shape. NaN and out-of-range genes are left to the
// engine, which reports those genomes invalid (bad_genome) as in a run (ruda eval --genome
// refuses a file holding them)
std::vector<Genome> genomes_from_array(const py::object& object) {
  const std::string expected =
      "a numpy.ndarray of float64 with shape (N, " + std::to_string(kGenomeSize) + ")";
  if (!py::isinstance<py::array>(object)) {
    throw py::type_error("genomes must be " + expected + ", not " +
                         std::string(py::str(py::type::of(object).attr("__name__"))));
  }
  auto a = py::reinterpret_borrow<py::array>(object);
  if (!a.dtype().is(py::dtype::of<double>())) {
    throw py::type_error("genomes must be " + expected + ", not " +
                         std::string(py::str(a.dtype())) + " (convert with .astype(np.float64))");
  }
  if (a.ndim() != 2 || a.shape(1) != kGenomeSize) {
    throw py::value_error("genomes must have shape (N, " + std::to_string(kGenomeSize) + "), not " +
                          shape_text(a) + (a.ndim() == 1 ? " (one genome: genomes[None, :])" : ""));
  }
  auto v = a.unchecked<double, 2>();
  std::vector<Genome> genomes(static_cast<std::size_t>(a.shape(0)), Genome(kGenomeSize));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    for (py::ssize_t k = 0; k < kGenomeSize; ++k) genomes[i][k] = v(i, k);
  }
  return genomes;
}

class Engine {
 public:
  Engine(const std::optional<std::filesystem::path>& model_path, int threads)
      : model_path_(model_path ? model_path->string() : default_model_path()),
        model_(checked_load(model_path_, threads)),
        evaluator_(model_.get(), threads) {}

  py::dict evaluate(const py::object& genomes_object) {
    std::vector<Genome> genomes = genomes_from_array(genomes_object);
    std::vector<EvaluationResult> results(genomes.size());
    {
      // the batch runs on the evaluator's OpenMP threads; other Python threads go on meanwhile.
      // one batch at a time per engine: a second caller waits here, without the GIL
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      evaluator_.submit(genomes);
      EvaluationResult r;
      while (evaluator_.next(r)) results[r.index] = std::move(r);
    }
    return results_to_dict(results);
  }

  const std::string& model_path() const { return model_path_; }
  int threads() const { return evaluator_.concurrency(); }
  double timestep() const { return model_->opt.timestep; }

 private:
  static ModelPtr checked_load(const std::string& path, int threads) {
    if (threads < 0 || threads > kMaxThreads) {
      throw py::value_error("threads must be within [0, " + std::to_string(kMaxThreads) +
                            "] (0: one per core), not " + std::to_string(threads));
    }
    return load_model(path);
  }

  std::string model_path_;
  ModelPtr model_;
  BatchEvaluator evaluator_;
  std::mutex mutex_;
};

py::array_t<double> random_genome_array(std::uint64_t seed, py::ssize_t count) {
  if (count < 0) throw py::value_error("count must be >= 0, not " + std::to_string(count));
  py::array_t<double> a({count, py::ssize_t{kGenomeSize}});
  double* out = a.mutable_data();
  for (const Genome& g : random_genomes(seed, static_cast<std::size_t>(count))) {
    out = std::copy(g.begin(), g.end(), out);
  }
  return a;
}

}  // namespace

void bind_engine(py::module_& m) {
  py::class_<Engine>(m, "Engine", R"(The hexapod's MuJoCo model and a pool of simulation threads.

Engine(model_path=None, threads=0): model_path None is the model ruda's CLI uses by default;
threads 0 is one per core (OMP_NUM_THREADS when set).)")
      .def(py::init<const std::optional<std::filesystem::path>&, int>(),
           py::arg("model_path") = py::none(), py::arg("threads") = 0)
      .def("evaluate", &Engine::evaluate, py::arg("genomes"),
           R"(Evaluates a batch: genomes is a float64 array (N, 308), one genome a row.

Returns a dict of numpy arrays, one row per genome in order, with ruda eval's fields: status
(str), valid (bool), reason (str, '' when valid), final_pose and final_pose_initial_frame
(N, 6: x y z roll pitch yaw; the paper's angles in the world frame, X-Y-Z Euler angles in the
initial frame), up_z (N: the final up axis's z, -1 on its back), duty_factor (N, 6),
body_orientation (N, 6), steps (int64), mean_contacts, airborne, max_joint_speed (rad/s), max_joint_torque (N m), streams (N, 18, 30).
The GIL is released while the batch runs.)")
      .def_property_readonly("model_path", &Engine::model_path)
      .def_property_readonly("threads", &Engine::threads, "simulation threads")
      .def_property_readonly("timestep", &Engine::timestep, "the model's physics step (s)");
  m.def("random_genomes", &random_genome_array, py::arg("seed"), py::arg("count"),
        "genomes 0..count-1 of ruda's random batch `seed` (ruda eval --random count --seed seed)");
}

}  // namespace ruda::python
