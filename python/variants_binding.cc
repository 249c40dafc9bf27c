// ruda.variants(): the five algorithms' parts, from the QD core's own table (qd/variants.h)
#include <array>

#include "python/bindings.h"
#include "qd/variants.h"

namespace py = pybind11;

namespace ruda::python {
namespace {

const char* descriptor_kind_name(DescriptorKind k) {
  switch (k) {
    case DescriptorKind::kLearned:
      return "learned";
    case DescriptorKind::kMeanStreams:
      return "mean_streams";
    case DescriptorKind::kHandCoded:
      return "hand_coded";
  }
  return "unknown";
}

py::dict variants() {
  constexpr std::array kAll = {Variant::kRuda, Variant::kAurora, Variant::kRmes, Variant::kMes,
                               Variant::kHc};
  py::dict d;
  for (Variant v : kAll) {
    const VariantTraits t = variant_traits(v);
    py::dict parts;
    parts["descriptor"] = descriptor_kind_name(t.descriptor);
    parts["fitness"] = t.fitness;
    parts["relevance"] = t.relevance;
    d[variant_name(v)] = parts;
  }
  return d;
}

}  // namespace

void bind_variants(py::module_& m) {
  m.def("variants", &variants,
        R"(The five variants and their parts, as a run builds them (the paper's Table 3).

Returns {name: {'descriptor': 'learned' | 'mean_streams' | 'hand_coded', 'fitness': bool
(the task's fitness decides between neighbours), 'relevance': bool (a task solver's buffer
stretches the archive's distances)}} for ruda, aurora, rmes, mes and hc: the names a run's
config.json "variant" takes.)");
}

}  // namespace ruda::python
