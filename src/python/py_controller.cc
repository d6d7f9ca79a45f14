#include "python/py_controller.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <stdexcept>

#include "controllers/plugin.h"
#include "python/controller_watchdog.h"
#include "python/dynamic_section.h"
#include "scenario/load.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace mmbench {
namespace {

// A read-only numpy view of an Eigen matrix held by the controller (column-major).
py::array View(Eigen::Ref<Eigen::MatrixXd> m, const py::handle& owner) {
  const auto s = static_cast<py::ssize_t>(sizeof(double));
  py::array a({m.rows(), m.cols()}, {s, s * m.outerStride()}, m.data(), owner);
  a.attr("flags").attr("writeable") = false;
  return a;
}
py::array VectorView(Eigen::Ref<Eigen::VectorXd> v, const py::handle& owner) {
  py::array a({v.size()}, {static_cast<py::ssize_t>(sizeof(double))}, v.data(), owner);
  a.attr("flags").attr("writeable") = false;
  return a;
}

py::object Namespace(py::dict fields) {
  return py::module_::import("types").attr("SimpleNamespace")(**fields);
}

py::dict ParamsDict(const DynamicSection& section) {
  py::dict d;
  for (const DynamicField& f : section.fields()) {
    d[f.key.c_str()] = std::visit([](const auto& v) { return py::cast(v); }, f.value);
  }
  return d;
}

DynamicValue FieldValue(const std::string& key, const py::handle& v) {
  // a default that no scenario file can hold (NaN, inf) would not load back from its dump
  const auto finite = [&](const std::vector<double>& values) {
    for (const double x : values) {
      if (!std::isfinite(x)) {
        throw std::runtime_error("parameter '" + key + "': the default " +
                                 py::repr(v).cast<std::string>() + " is not finite");
      }
    }
  };
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::int_>(v)) return v.cast<int>();
  if (py::isinstance<py::float_>(v)) {
    finite({v.cast<double>()});
    return v.cast<double>();
  }
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    std::vector<double> values;
    try {
      values = v.cast<std::vector<double>>();
    } catch (const py::cast_error&) {
    }
    if (!values.empty() || py::len(v) == 0) {
      finite(values);
      return values;
    }
  }
  throw std::runtime_error("parameter '" + key + "': the default " +
                           py::repr(v).cast<std::string>() +
                           " is none of float, int, bool, str or a list of floats");
}

// The buffers a Python controller's arguments view, refreshed at every tick.
struct Buffers {
  Eigen::VectorXd q, qd, F_S, imu_accel, imu_gyro, V_IB, ref_p, ref_V, ref_A, ref_f, ref_K_f, x_dot;
  Eigen::MatrixXd X_IB, ref_R, X_AT, X_IT;
  void Resize(int n) {
    q.setZero(n);
    qd.setZero(n);
    for (Eigen::VectorXd* v : {&F_S, &V_IB, &ref_V, &ref_A, &ref_f, &ref_K_f, &x_dot})
      v->setZero(6);
    for (Eigen::VectorXd* v : {&imu_accel, &imu_gyro, &ref_p}) v->setZero(3);
    ref_R.setIdentity(3, 3);
    for (Eigen::MatrixXd* m : {&X_IB, &X_AT, &X_IT}) m->setIdentity(4, 4);
  }
};

class PyController final : public Controller {
 public:
  PyController(py::handle cls, const DynamicSection& params) {
    py::gil_scoped_acquire gil;
    params_ = ParamsDict(params);
    const ControllerCall call;
    self_ = cls();
  }
  ~PyController() override {
    py::gil_scoped_acquire gil;
    self_ = py::object();
    params_ = py::object();
    state_ = reference_ = model_ = owner_ = py::object();
  }

  void Configure(const ControllerContext& c) override {
    dynamics_.emplace(*c.model);
    const int n = c.model->dof();
    terms_.Resize(n);
    coupling_.Resize(n);
    b_.Resize(n);
    X_BA_ = c.X_BA;
    py::gil_scoped_acquire gil;
    owner_ = py::capsule(this, [](void*) {});
    const py::handle o = owner_;
    state_ = Namespace(py::dict("t"_a = 0.0, "q"_a = VectorView(b_.q, o),
                                "qd"_a = VectorView(b_.qd, o), "X_IB"_a = View(b_.X_IB, o),
                                "V_IB"_a = VectorView(b_.V_IB, o), "F_S"_a = VectorView(b_.F_S, o),
                                "imu_accel"_a = VectorView(b_.imu_accel, o),
                                "imu_gyro"_a = VectorView(b_.imu_gyro, o)));
    reference_ =
        Namespace(py::dict("p"_a = VectorView(b_.ref_p, o), "R"_a = View(b_.ref_R, o),
                           "V"_a = VectorView(b_.ref_V, o), "A"_a = VectorView(b_.ref_A, o),
                           "f"_a = VectorView(b_.ref_f, o), "K_f"_a = VectorView(b_.ref_K_f, o)));
    model_ = Namespace(py::dict("M"_a = View(terms_.M, o), "C"_a = View(terms_.C, o),
                                "G"_a = VectorView(terms_.G, o), "J"_a = View(terms_.J, o),
                                "Jdot"_a = View(terms_.Jdot, o), "X_AT"_a = View(b_.X_AT, o),
                                "X_IT"_a = View(b_.X_IT, o), "J_hat"_a = View(coupling_.J_hat, o),
                                "x_dot"_a = VectorView(b_.x_dot, o)));
    const Eigen::MatrixXd X_BA = c.X_BA.matrix();
    const py::object context = Namespace(
        py::dict("params"_a = params_, "dof"_a = n, "period"_a = c.period, "X_BA"_a = X_BA,
                 "torque_limit"_a = c.torque_limit, "q_initial"_a = c.q_initial,
                 "tool_mass"_a = c.tool_mass, "p_TS"_a = Eigen::VectorXd(c.p_TS)));
    Call("configure", context);
  }

  void Reset(const MeasuredState& state) override {
    failure_.clear();
    Refresh(state, nullptr);
    py::gil_scoped_acquire gil;
    state_.attr("t") = state.t;
    Call("reset", state_);
  }

  void Update(const MeasuredState& state, const TaskReference& reference,
              Eigen::VectorXd& tau) noexcept override {
    Refresh(state, &reference);
    py::gil_scoped_acquire gil;
    try {
      state_.attr("t") = state.t;
      py::object torques;
      {
        const ControllerCall call;  // only the controller's own code
        torques = self_.attr("update")(state_, reference_, model_);
      }
      const auto out = py::array_t<double, py::array::forcecast>::ensure(torques);
      if (!out || out.ndim() != 1 || out.shape(0) != tau.size()) {
        failure_ = "update must return " + std::to_string(tau.size()) +
                   " joint torques (a sequence of floats)";
      } else {
        for (Eigen::Index i = 0; i < tau.size(); ++i) tau(i) = out.at(i);
      }
    } catch (py::error_already_set& e) {
      failure_ = PythonTraceback(e);
    } catch (const std::exception& e) {
      failure_ = e.what();
    }
    if (!failure_.empty()) tau.setZero();
  }

  const char* Failure() const noexcept override {
    return failure_.empty() ? nullptr : failure_.c_str();
  }

 private:
  // configure and reset: an exception stops the run before it starts
  void Call(const char* method, const py::object& arg) {
    if (!py::hasattr(self_, method)) return;
    try {
      const ControllerCall call;
      self_.attr(method)(arg);
    } catch (py::error_already_set& e) {
      throw std::runtime_error(std::string("Python controller's ") + method + " failed:\n" +
                               PythonTraceback(e));
    }
  }

  void Refresh(const MeasuredState& s, const TaskReference* r) {
    dynamics_->Compute(s.q, s.qd, terms_);
    ComputeCoupling(X_BA_, s.base, terms_, s.qd, coupling_);
    b_.q = s.q;
    b_.qd = s.qd;
    b_.X_IB = s.base.X_IB.matrix();
    b_.V_IB = s.base.V_IB;
    b_.F_S = s.F_S;
    b_.imu_accel = s.imu_accel;
    b_.imu_gyro = s.imu_gyro;
    b_.X_AT = terms_.X_AT.matrix();
    b_.X_IT = coupling_.X_IT.matrix();
    b_.x_dot = coupling_.x_dot;
    if (r) {
      b_.ref_p = r->p;
      b_.ref_R = r->R;
      b_.ref_V = r->V;
      b_.ref_A = r->A;
      b_.ref_f = r->f;
      b_.ref_K_f = r->K_f;
    }
  }

  py::object self_, params_, state_, reference_, model_, owner_;
  std::optional<NominalDynamics> dynamics_;
  NominalTerms terms_;
  CouplingTerms coupling_;
  Buffers b_;
  Eigen::Isometry3d X_BA_ = Eigen::Isometry3d::Identity();
  std::string failure_;
};

}  // namespace

std::string PythonTraceback(py::error_already_set& e) {
  const py::object format = py::module_::import("traceback").attr("format_exception");
  std::string text;
  for (const py::handle line : format(e.type(), e.value(), e.trace()))
    text += line.cast<std::string>();
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

void RegisterPythonController(const std::string& id, py::object cls, const std::string& section,
                              py::dict defaults, const std::string& help) {
  std::vector<DynamicField> fields;
  for (const auto& [key, value] : defaults) {
    const std::string k = py::str(key);
    fields.push_back({k, FieldValue(k, value)});
  }
  auto defaults_section = std::make_unique<DynamicSection>(
      std::move(fields), "parameter of the Python controller " + id);
  // the registry lives to the end of the process, after the interpreter: it keeps the class
  // by a reference that is never released
  PyObject* klass = cls.release().ptr();
  AddControllers([&](ControllerRegistrar& r) {
    if (!section.empty()) {
      r.AddSection(section, "the Python controller " + id + "'s parameters",
                   std::move(defaults_section));
    }
    r.AddController(id, help,
                    [klass, section](const ParamSections& p) -> std::unique_ptr<Controller> {
                      static const DynamicSection none({});
                      return std::make_unique<PyController>(
                          klass, section.empty() ? none : GetDynamicSection(p, section));
                    });
  });
}

}  // namespace mmbench
