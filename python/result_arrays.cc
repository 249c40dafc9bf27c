#include "python/result_arrays.h"

#include <pybind11/numpy.h>

#include <limits>
#include <optional>
#include <string>

namespace py = pybind11;

namespace ruda::python {
namespace {

using Poses = Pose EvaluationResult::*;

// an (N, 6) array of a pose field of each result
py::array_t<double> pose_array(const std::vector<EvaluationResult>& results, Poses field) {
  py::array_t<double> a({static_cast<py::ssize_t>(results.size()), py::ssize_t{6}});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < results.size(); ++i) {
    const Pose& p = results[i].*field;
    const double row[6] = {p.x, p.y, p.z, p.roll, p.pitch, p.yaw};
    for (int k = 0; k < 6; ++k) v(i, k) = row[k];
  }
  return a;
}

// an (N, n) array of a fixed-size field of each result, or (N) for n = 1
template <typename T, typename Get>
py::array_t<T> rows(const std::vector<EvaluationResult>& results, py::ssize_t n, Get get) {
  const auto count = static_cast<py::ssize_t>(results.size());
  py::array_t<T> a = n == 1 ? py::array_t<T>(count) : py::array_t<T>({count, n});
  T* out = a.mutable_data();
  for (const auto& r : results) out = get(r, out);
  return a;
}

py::array strings(const std::vector<EvaluationResult>& results, bool reason) {
  py::list names;
  for (const auto& r : results)
    names.append(reason ? r.reason : std::string(status_name(r.status)));
  // numpy's unicode dtype; an empty batch still gets a one-dimensional array
  return py::module_::import("numpy").attr("array")(names, py::arg("dtype") = "U");
}

}  // namespace

py::dict results_to_dict(const std::vector<EvaluationResult>& results) {
  py::dict d;
  const auto n = static_cast<py::ssize_t>(results.size());
  d["status"] = strings(results, false);
  d["valid"] = rows<bool>(results, 1, [](const EvaluationResult& r, bool* o) {
    *o = r.valid();
    return o + 1;
  });
  d["reason"] = strings(results, true);
  d["final_pose"] = pose_array(results, &EvaluationResult::final_pose);
  d["final_pose_initial_frame"] = pose_array(results, &EvaluationResult::final_pose_initial);
  d["up_z"] = rows<double>(results, 1, [](const EvaluationResult& r, double* o) {
    *o = r.final_pose.up_z;
    return o + 1;
  });
  d["duty_factor"] = rows<double>(results, kLegs, [](const EvaluationResult& r, double* o) {
    return std::copy(r.duty_factor.begin(), r.duty_factor.end(), o);
  });
  d["body_orientation"] = rows<double>(results, 6, [](const EvaluationResult& r, double* o) {
    return std::copy(r.body_orientation.begin(), r.body_orientation.end(), o);
  });
  d["steps"] = rows<std::int64_t>(results, 1, [](const EvaluationResult& r, std::int64_t* o) {
    *o = r.steps;
    return o + 1;
  });
  auto scalar = [&](double EvaluationResult::*field) {
    return rows<double>(results, 1, [field](const EvaluationResult& r, double* o) {
      *o = r.*field;
      return o + 1;
    });
  };
  d["mean_contacts"] = scalar(&EvaluationResult::mean_contacts);
  d["airborne"] = scalar(&EvaluationResult::airborne);
  d["max_joint_speed"] = scalar(&EvaluationResult::max_joint_speed);
  d["max_joint_torque"] = scalar(&EvaluationResult::max_joint_torque);
  // stream-major in the result (streams[s * kSamples + t]): the rows of an (18, 30) block
  py::array_t<double> streams({n, py::ssize_t{kStreams}, py::ssize_t{kSamples}});
  double* out = streams.mutable_data();
  for (const auto& r : results) out = std::copy(r.streams.begin(), r.streams.end(), out);
  d["streams"] = streams;
  return d;
}

namespace {

// results[key] as a float64 array of shape (n, width) (width 0: shape (n)); n < 0 takes it from
// the array. throws KeyError when absent, ValueError for another shape
py::array_t<double, py::array::c_style> field(const py::object& results, const char* key,
                                              py::ssize_t& n, py::ssize_t width) {
  if (!py::bool_(results.attr("__contains__")(key))) {
    throw py::key_error(std::string("results have no '") + key + "'");
  }
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(results[key]);
  if (!a) throw py::value_error(std::string("results['") + key + "'] is not a numeric array");
  const bool shape_ok = width == 0 ? a.ndim() == 1 : a.ndim() == 2 && a.shape(1) == width;
  if (!shape_ok || (n >= 0 && a.shape(0) != n)) {
    std::string message = "results['";
    message += key;
    message += "'] must have shape (";
    message += n >= 0 ? std::to_string(n) : std::string("N");
    message += width == 0 ? std::string(",") : ", " + std::to_string(width);
    message += "), not ";
    message += shape_text(a);
    throw py::value_error(message);
  }
  n = a.shape(0);
  return a;
}

bool has(const py::object& results, const char* key) {
  return py::bool_(results.attr("__contains__")(key));
}

Pose pose_row(const py::array_t<double, py::array::c_style>& a, py::ssize_t i) {
  const double* p = a.data(i, 0);
  return {p[0], p[1], p[2], p[3], p[4], p[5]};
}

}  // namespace

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) {
    if (k > 0) s += ", ";
    s += std::to_string(a.shape(k));
  }
  s += a.ndim() == 1 ? ",)" : ")";
  return s;
}

std::vector<EvaluationResult> results_from_mapping(const py::object& results) {
  if (!py::hasattr(results, "__getitem__") || !py::hasattr(results, "__contains__")) {
    throw py::type_error(
        "results must be a mapping of arrays (Engine.evaluate's dict, or "
        "load_run(path)['archive'])");
  }
  py::ssize_t n = -1;
  auto pose = field(results, "final_pose", n, 6);
  const char* initial_key =
      has(results, "final_pose_initial_frame") ? "final_pose_initial_frame" : "final_pose_initial";
  auto initial = field(results, initial_key, n, 6);
  auto duty = field(results, "duty_factor", n, kLegs);
  auto orientation = field(results, "body_orientation", n, 6);
  std::vector<EvaluationResult> out(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) {
    EvaluationResult& r = out[i];
    r.index = i;
    r.final_pose = pose_row(pose, i);
    r.final_pose_initial = pose_row(initial, i);
    std::copy(duty.data(i, 0), duty.data(i, 0) + kLegs, r.duty_factor.begin());
    std::copy(orientation.data(i, 0), orientation.data(i, 0) + 6, r.body_orientation.begin());
  }
  // up_z: NaN when the mapping has none (0 is a pose: on its side)
  auto up = has(results, "up_z") ? std::optional(field(results, "up_z", n, 0)) : std::nullopt;
  for (py::ssize_t i = 0; i < n; ++i) {
    out[i].final_pose.up_z = up ? up->data()[i] : std::numeric_limits<double>::quiet_NaN();
  }
  if (has(results, "valid")) {
    auto valid =
        py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(results["valid"]);
    if (!valid || valid.ndim() != 1 || valid.shape(0) != n) {
      throw py::value_error("results['valid'] must have shape (" + std::to_string(n) + ",)");
    }
    for (py::ssize_t i = 0; i < n; ++i) {
      if (!valid.data()[i]) out[i].status = Status::kBadGenome;  // any invalid status: no data
    }
  }
  if (has(results, "max_joint_speed") && has(results, "max_joint_torque")) {
    auto speed = field(results, "max_joint_speed", n, 0);
    auto torque = field(results, "max_joint_torque", n, 0);
    for (py::ssize_t i = 0; i < n; ++i) {
      out[i].max_joint_speed = speed.data()[i];
      out[i].max_joint_torque = torque.data()[i];
    }
  } else if (has(results, "servo_extremes")) {
    auto extremes = field(results, "servo_extremes", n, 2);
    for (py::ssize_t i = 0; i < n; ++i) {
      out[i].max_joint_speed = extremes.data(i, 0)[0];
      out[i].max_joint_torque = extremes.data(i, 0)[1];
    }
  }
  return out;
}

}  // namespace ruda::python
