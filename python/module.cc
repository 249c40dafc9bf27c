// _ruda: the engine seen from Python (the ruda package, python/ruda/, wraps it).
#include "engine/controller.h"
#include "engine/mujoco_model.h"
#include "python/bindings.h"
#include "tasks/run/run_folder.h"

PYBIND11_MODULE(_ruda, m) {
  m.doc() = "ruda's hexapod engine: batches of genomes evaluated by MuJoCo on OpenMP threads";
  m.attr("GENOME_SIZE") = ruda::kGenomeSize;
  m.attr("GENOME_LOWER") = ruda::kGenomeLower;
  m.attr("GENOME_UPPER") = ruda::kGenomeUpper;
  m.attr("__version__") = RUDA_VERSION;
  // a run folder's file names, as the CLI writes them (tasks/run/run_folder.h)
  pybind11::dict run_files;
  run_files["config"] = ruda::RunFolder::kConfig;
  run_files["progress"] = ruda::RunFolder::kProgress;
  run_files["checkpoint"] = ruda::RunFolder::kCheckpoint;
  run_files["summary"] = ruda::RunFolder::kSummary;
  run_files["archive"] = ruda::RunFolder::kArchive;
  m.attr("RUN_FILES") = run_files;
  m.def("mujoco_version", &ruda::mujoco_version, "MuJoCo's version, as \"2.2.2\"");
  m.def("default_model_path", &ruda::default_model_path,
        "the model ruda's CLI uses when --model is not given");
  ruda::python::bind_engine(m);
  ruda::python::bind_descriptors(m);
  ruda::python::bind_variants(m);
}
