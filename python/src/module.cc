// rotoraero._core: the Python bindings of the rotoraero libraries (docs/python.md). The
// functions here call the same C++ as the CLI (apps/commands/): the case reader and
// model checks (study/case_check.h), the analyses, the JSON writers of io/ and the sweep
// of study/sweep.h. The friendly API (numpy fields, Dask) is python/rotoraero/*.py.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/analysis.h"
#include "core/constants.h"
#include "core/error.h"
#include "core/phase_timer.h"
#include "fem/modes.h"
#include "fem/structure.h"
#include "io/analysis_report.h"
#include "io/case_reader.h"
#include "io/modes_report.h"
#include "io/sweep_spec.h"
#include "io/table_writer.h"
#include "study/case_check.h"
#include "study/sweep.h"
#include "study/sweep_output.h"
#include "study/sweep_transport.h"

namespace py = pybind11;
using namespace rotoraero;

namespace {

// A case loaded from a file: the validated Case and its source (text, path, --set
// overrides), which is what travels to other processes.
struct PyCase {
  CaseSource source;
  Case c;
};

// The case again with the model checks of a command (the CLI's validation of that
// command), and the structure they build.
Case Checked(const PyCase& pc, const CaseCheck& check) {
  return ParseCase(pc.source.text, pc.source.path, pc.source.sets, check);
}

void CheckNumber(const char* name, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi))
    throw InputError(fmt::format("{} = {}: must be in [{}, {}]", name, v, lo, hi));
}

struct PyModes {
  std::string json;
  std::string warning;  // SizeWarning, as the CLI prints it
};

struct PyTrim {
  double mu = 0.0;
  TrimResult trim;
  std::string json;
};

// An analysis result; `case_name` for its JSON.
struct PyAnalysis {
  std::string case_name;
  std::shared_ptr<const AnalysisResult> r;
};

struct PySweep {
  std::string case_name;
  SweepSpec spec;
  std::shared_ptr<SweepResult> r;
};

// A sweep whose points are evaluated elsewhere: every point loaded (so validated) and
// nothing computed; results arrive by set_point / fail_point.
struct PySweepPlan {
  std::string case_name;
  CaseSource source;
  SweepSpec spec;
  std::shared_ptr<SweepResult> r;
};

py::array_t<std::complex<double>> Exponents(const std::vector<FloquetExponent>& v) {
  py::array_t<std::complex<double>> a(static_cast<py::ssize_t>(v.size()));
  auto m = a.mutable_unchecked<1>();
  for (size_t i = 0; i < v.size(); ++i) m(i) = v[i].exponent();
  return a;
}

py::array_t<double> Array(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::dict Iteration(const QuasilinearizationIteration& it) {
  py::dict d;
  d["iteration"] = it.iteration;
  d["response_change"] = it.response_change;
  d["exponent_change"] = it.exponent_change;
  d["exponents"] = Exponents(it.exponents);
  d["function_evaluations"] = it.function_evaluations;
  d["model_evaluations"] = it.model_evaluations;
  d["plain_start"] = it.plain_start;
  d["steps"] = it.steps;
  d["seconds"] = it.seconds;
  return d;
}

// The structure of a sweep line on a worker, kept for the line's next points: a worker
// process evaluates many points, and the structure (targets solved, mesh built: about
// 0.2 s for the stiff in-plane blade) depends on the case, not on flight.mu. Keyed by
// the source and the overrides other than flight.mu; BuildSweepStructure is
// deterministic, so a point's result does not depend on which worker had it cached.
std::shared_ptr<const Structure> LineStructure(const std::string& text, const std::string& path,
                                               const std::vector<std::string>& sets,
                                               const std::vector<std::string>& overrides,
                                               const Case& c, std::string* error) {
  static std::mutex mutex;
  struct Entry {
    std::string key;
    std::shared_ptr<const Structure> structure;
    std::string error;
  };
  static std::list<Entry> cache;  // most recent first
  constexpr size_t kEntries = 4;
  std::string key = path + '\n' + text;
  for (const std::string& o : sets) key += '\n' + o;
  key += "\n--";
  for (const std::string& o : overrides)
    if (o.rfind("flight.mu=", 0) != 0) key += '\n' + o;
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (auto it = cache.begin(); it != cache.end(); ++it)
      if (it->key == key) {
        cache.splice(cache.begin(), cache, it);
        *error = it->error;
        return it->structure;
      }
  }
  std::optional<Structure> s = BuildSweepStructure(c, error);
  auto built = s ? std::make_shared<const Structure>(std::move(*s)) : nullptr;
  std::lock_guard<std::mutex> lock(mutex);
  cache.push_front({key, built, *error});
  if (cache.size() > kEntries) cache.pop_back();
  return built;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "rotoraero's C++ core (use the rotoraero package, not this module)";

  // InputError: .where ("file:line", "--set" or ""), .key ("blade.x_I" or ""), .message.
  // FileError: OSError; UsageError: ValueError.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object err = py::reinterpret_borrow<py::object>(input_error.ptr())(e.what());
      err.attr("where") = e.where();
      err.attr("key") = e.key();
      err.attr("message") = e.message();
      PyErr_SetObject(input_error.ptr(), err.ptr());
    } catch (const FileError& e) {  // core/error.h: a file-system failure
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const UsageError& e) {  // a call against the C++ API's contract
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  py::class_<PyCase, std::shared_ptr<PyCase>>(m, "Case")
      .def_property_readonly("name", [](const PyCase& c) { return c.c.name; })
      .def_property_readonly("description", [](const PyCase& c) { return c.c.description; })
      .def_property_readonly("path", [](const PyCase& c) { return c.source.path; })
      .def_property_readonly("text", [](const PyCase& c) { return c.source.text; })
      .def_property_readonly("sets", [](const PyCase& c) { return c.source.sets; })
      .def_property_readonly("mu", [](const PyCase& c) { return c.c.flight.mu; })
      .def_property_readonly("model",
                             [](const PyCase& c) {
                               return c.c.model.type == ModelType::kRigidFlap ? "rigid-flap"
                                                                              : "elastic-blade";
                             })
      .def(py::pickle(
          [](const PyCase& c) {
            return py::make_tuple(c.source.text, c.source.path, c.source.sets);
          },
          [](const py::tuple& t) {
            auto c = std::make_shared<PyCase>();
            c->source = {t[0].cast<std::string>(), t[1].cast<std::string>(),
                         t[2].cast<std::vector<std::string>>()};
            c->c = ParseCase(c->source.text, c->source.path, c->source.sets);
            return c;
          }));

  m.def(
      "load_case",
      [](const std::string& path, const std::vector<std::string>& sets) {
        auto c = std::make_shared<PyCase>();
        c->source = ReadCaseSource(path, sets, &c->c);
        return c;
      },
      py::arg("path"), py::arg("sets"));
  m.def(
      "case_from_text",
      [](const std::string& text, const std::string& path, const std::vector<std::string>& sets) {
        auto c = std::make_shared<PyCase>();
        c->source = {text, path, sets};
        c->c = ParseCase(text, path, sets);
        return c;
      },
      py::arg("text"), py::arg("path"), py::arg("sets"));

  py::class_<PyModes>(m, "Modes")
      .def_readonly("json", &PyModes::json)
      .def_readonly("warning", &PyModes::warning);
  m.def(
      "modes",
      [](const PyCase& pc, int count, bool uncoupled, double collective_deg) {
        if (count < 1 || count > 100000)
          throw InputError(fmt::format("count = {}: must be in [1, 100000]", count));
        CheckNumber("collective_deg", collective_deg, -45.0, 45.0);
        ModesReportOptions opt{
            .count = count, .uncoupled = uncoupled, .collective_deg = collective_deg};
        py::gil_scoped_release release;
        std::optional<Structure> s;
        Case c = Checked(pc, ElasticModelCheck(CaseUse::kModes, &s));
        ModeSet set =
            ComputeModes(s->mesh, {.uncoupled = uncoupled, .theta = collective_deg * kDegToRad});
        return PyModes{JsonText(ModesJson(c.name, *s, set, opt)), SizeWarning(c, *s)};
      },
      py::arg("case"), py::arg("count"), py::arg("uncoupled"), py::arg("collective_deg"));

  py::class_<TrimResult>(m, "TrimResult")
      .def_readonly("theta0", &TrimResult::theta0)
      .def_readonly("theta1c", &TrimResult::theta1c)
      .def_readonly("theta1s", &TrimResult::theta1s)
      .def_readonly("alpha_R", &TrimResult::alpha_R)
      .def_readonly("inflow", &TrimResult::lambda)
      .def_readonly("iterations", &TrimResult::iterations)
      .def_property_readonly("converged", [](const TrimResult& t) { return t.converged(); })
      .def_property_readonly(
          "termination",
          [](const TrimResult& t) { return std::string(TerminationName(t.termination)); })
      .def_property_readonly("reason",
                             [](const TrimResult& t) { return std::string(ReasonName(t.reason)); })
      .def_property_readonly("residuals",
                             [](const TrimResult& t) { return Eigen::VectorXd(t.residuals); })
      .def_property_readonly("residual_history",
                             [](const TrimResult& t) { return Array(t.residual_history); })
      .def_readonly("message", &TrimResult::message)
      .def_property_readonly("hub_loads",
                             [](const TrimResult& t) {
                               py::dict d;
                               d["thrust"] = t.hub.thrust;
                               d["h_force"] = t.hub.h_force;
                               d["pitch_moment"] = t.hub.pitch_moment;
                               d["roll_moment"] = t.hub.roll_moment;
                               return d;
                             })
      .def_readonly("weight_coefficient", &TrimResult::weight_coefficient)
      .def_readonly("beta0", &TrimResult::beta0)
      .def_readonly("beta1c", &TrimResult::beta1c)
      .def_readonly("beta1s", &TrimResult::beta1s);

  py::class_<PyTrim>(m, "Trim")
      .def_readonly("mu", &PyTrim::mu)
      .def_readonly("result", &PyTrim::trim)
      .def_readonly("json", &PyTrim::json);
  m.def(
      "trim",
      [](const PyCase& pc, std::optional<double> mu) {
        if (mu) CheckNumber("mu", *mu, 0.0, 1.0);
        py::gil_scoped_release release;
        std::optional<Structure> s;
        Case c = Checked(pc, ElasticModelCheck(CaseUse::kTrim, &s));
        PyTrim t;
        t.mu = mu.value_or(c.flight.mu);
        t.trim = TrimCase(c, *s, t.mu);
        t.json = JsonText(TrimJson(t.mu, t.trim));
        return t;
      },
      py::arg("case"), py::arg("mu"));

  py::class_<IdentifiedMode>(m, "IdentifiedMode")
      .def_readonly("label", &IdentifiedMode::label)
      .def_readonly("type", &IdentifiedMode::type)
      .def_readonly("zeta", &IdentifiedMode::zeta)
      .def_readonly("omega", &IdentifiedMode::omega)
      .def_readonly("omega_principal", &IdentifiedMode::omega_principal)
      .def_readonly("branch", &IdentifiedMode::branch)
      .def_readonly("is_real", &IdentifiedMode::is_real)
      .def_readonly("participation", &IdentifiedMode::participation)
      .def_readonly("participations", &IdentifiedMode::participations)
      .def_readonly("mac", &IdentifiedMode::mac)
      .def_readonly("branch_confidence", &IdentifiedMode::branch_confidence)
      .def_readonly("locked", &IdentifiedMode::locked)
      .def_readonly("locked_zeta", &IdentifiedMode::locked_zeta)
      .def_readonly("ambiguous", &IdentifiedMode::ambiguous)
      .def_readonly("note", &IdentifiedMode::note)
      .def_readonly("eigenvector", &IdentifiedMode::eigenvector)
      .def("__repr__", [](const IdentifiedMode& x) {
        return fmt::format("<mode {} {:.6g}{:+.6g}i per rev>", x.label.empty() ? "?" : x.label,
                           x.zeta, x.omega);
      });

  py::class_<PyAnalysis>(m, "Analysis")
      .def_property_readonly("mu", [](const PyAnalysis& a) { return a.r->mu; })
      .def_property_readonly("ok", [](const PyAnalysis& a) { return a.r->ok(); })
      .def_property_readonly("failure", [](const PyAnalysis& a) { return a.r->failure; })
      .def_property_readonly("termination",
                             [](const PyAnalysis& a) {
                               return std::string(TerminationName(a.r->status().termination));
                             })
      .def_property_readonly(
          "reason",
          [](const PyAnalysis& a) { return std::string(ReasonName(a.r->status().reason)); })
      .def_property_readonly("trim", [](const PyAnalysis& a) { return a.r->trim; })
      .def_property_readonly("modes", [](const PyAnalysis& a) { return a.r->modes; })
      .def_property_readonly("psi_deg", [](const PyAnalysis& a) { return Array(a.r->tip.psi_deg); })
      .def_property_readonly("tip_flap", [](const PyAnalysis& a) { return Array(a.r->tip.flap); })
      .def_property_readonly("tip_lag", [](const PyAnalysis& a) { return Array(a.r->tip.lag); })
      .def_property_readonly("tip_torsion_deg",
                             [](const PyAnalysis& a) { return Array(a.r->tip.torsion_deg); })
      .def_property_readonly("trace_sum_exponents",
                             [](const PyAnalysis& a) { return a.r->trace.sum_exponents; })
      .def_property_readonly("trace_mean",
                             [](const PyAnalysis& a) { return a.r->trace.mean_trace; })
      .def_property_readonly("response_converged",
                             [](const PyAnalysis& a) { return a.r->response.converged(); })
      .def_property_readonly("response_message",
                             [](const PyAnalysis& a) { return a.r->response.message; })
      .def_property_readonly("history",
                             [](const PyAnalysis& a) {
                               py::list l;
                               for (const auto& it : a.r->response.history) l.append(Iteration(it));
                               return l;
                             })
      .def_property_readonly(
          "floquet_exponents",
          [](const PyAnalysis& a) { return Exponents(a.r->response.floquet.exponents); })
      .def_property_readonly("transition",
                             [](const PyAnalysis& a) { return a.r->response.floquet.transition; })
      .def_property_readonly("phase_seconds",
                             [](const PyAnalysis& a) {
                               py::dict d;
                               for (int i = 0; i < static_cast<int>(Phase::kCount); ++i)
                                 d[py::str(std::string(PhaseName(Phase(i))))] =
                                     a.r->times.seconds[i];
                               return d;
                             })
      .def_property_readonly("basis_modes",
                             [](const PyAnalysis& a) {
                               py::list l;
                               for (const Mode& b : a.r->basis_modes) {
                                 py::dict d;
                                 d["label"] = b.label;
                                 d["type"] = b.type;
                                 d["frequency"] = b.frequency;
                                 d["energy"] =
                                     py::make_tuple(b.energy_flap, b.energy_lag, b.energy_torsion);
                                 d["shape"] = b.shape;
                                 l.append(d);
                               }
                               return l;
                             })
      .def_property_readonly("has_response",
                             [](const PyAnalysis& a) { return !a.r->response.response.empty(); })
      .def(
          "states",
          [](const PyAnalysis& a, const std::vector<double>& psi_deg) {
            const PeriodicInterpolant& q = a.r->response.response;
            if (q.empty())
              throw InputError(
                  "states: no periodic response in this result (a failed "
                  "analysis, or a point of a distributed sweep)");
            Eigen::MatrixXd out(psi_deg.size(), q.dimension());
            Eigen::VectorXd x;
            for (size_t i = 0; i < psi_deg.size(); ++i) {
              q.Evaluate(psi_deg[i] * kDegToRad, &x, nullptr);
              out.row(i) = x.transpose();
            }
            return out;
          },
          py::arg("psi_deg"))
      .def("json", [](const PyAnalysis& a) { return JsonText(AnalysisJson(a.case_name, *a.r)); });

  m.def(
      "analyze",
      [](const PyCase& pc, std::optional<double> mu) {
        if (mu) CheckNumber("mu", *mu, 0.0, 3.0);
        std::string warning;
        std::shared_ptr<AnalysisResult> r;
        std::string name;
        {
          py::gil_scoped_release release;
          std::optional<Structure> s;
          Case c = Checked(pc, ModelCheck(CaseUse::kAnalysis, &s, &warning));
          name = c.name;
          const double at_mu = mu.value_or(c.flight.mu);
          CheckAnalysisMu(c, at_mu, "mu =");
          r = std::make_shared<AnalysisResult>(c.model.type == ModelType::kRigidFlap
                                                   ? AnalyzeRigidFlap(c, at_mu)
                                                   : Analyze(c, *s, at_mu));
          if (s) {
            const std::string size = SizeWarning(c, *s);  // as the CLI, after the RK4 one
            if (!size.empty()) warning += (warning.empty() ? "" : "\n") + size;
          }
        }
        return py::make_tuple(PyAnalysis{name, r}, warning);
      },
      py::arg("case"), py::arg("mu"));

  py::class_<SweepSpec>(m, "SweepSpec")
      .def(py::init(&ParseSweepSpec), py::arg("mu"), py::arg("vary"))
      .def_readonly("mu", &SweepSpec::mu)
      .def_property_readonly("num_points", &SweepSpec::NumPoints)
      .def_property_readonly("points_per_line", &SweepSpec::PointsPerLine)
      .def_property_readonly("vary", [](const SweepSpec& s) {
        py::list l;
        for (const auto& a : s.vary) l.append(py::make_tuple(a.key, a.values));
        return l;
      });

  py::class_<PySweep>(m, "Sweep")
      .def_property_readonly("case_name", [](const PySweep& s) { return s.case_name; })
      .def_property_readonly("jobs", [](const PySweep& s) { return s.r->jobs; })
      .def_property_readonly("seconds", [](const PySweep& s) { return s.r->seconds; })
      .def_property_readonly("failed", [](const PySweep& s) { return s.r->failed(); })
      .def("__len__", [](const PySweep& s) { return s.r->points.size(); })
      .def(
          "point",
          [](const PySweep& s, int i) {
            if (i < 0 || i >= static_cast<int>(s.r->points.size()))
              throw py::index_error("sweep point index out of range");
            const SweepPointResult& p = s.r->points[i];
            py::dict values;
            for (const SweepValue& v : p.point.values) values[py::str(v.key)] = v.value;
            // The analysis shares the sweep's lifetime.
            std::shared_ptr<const AnalysisResult> r(s.r, &p.result);
            return py::make_tuple(p.point.index, p.point.Label(), values, p.seconds,
                                  PyAnalysis{s.case_name, r});
          },
          py::arg("index"))
      .def("json", [](const PySweep& s) { return JsonText(SweepJson(s.case_name, s.spec, *s.r)); })
      .def("summary", [](const PySweep& s) { return SweepSummaryTable(s.spec, *s.r); })
      .def(
          "write",
          [](const PySweep& s, const std::string& dir, bool plots, std::optional<double> tip_mu) {
            SweepOutput out;
            {
              py::gil_scoped_release release;
              out = WriteSweepOutput(dir, s.case_name, s.spec, *s.r,
                                     {.plots = plots, .tip_mu = tip_mu});
            }
            std::vector<std::string> files;
            for (const auto& f : out.files) files.push_back(f.string());
            for (const PlotResult& p : out.plots)
              if (p.status == PlotStatus::kOk) files.push_back(p.png.string());
            std::string warning;
            if (out.no_gnuplot)
              warning =
                  "gnuplot not found: data and plot scripts (.gp) written, no images "
                  "(apt-get install gnuplot-nox)";
            else
              warning = out.plot_warning;
            return py::make_tuple(files, warning);
          },
          py::arg("dir"), py::arg("plots"), py::arg("tip_mu"));

  m.def("format_value", &FormatOverrideValue, py::arg("value"));
  m.def("check_output_directory",
        [](const std::string& dir) { CheckOutputDirectory(dir, "output"); });

  m.def(
      "run_sweep",
      [](const PyCase& pc, const SweepSpec& spec, int jobs, bool track, int tip_points) {
        if (jobs < 0 || jobs > 256)
          throw InputError(fmt::format("jobs = {}: must be in [0, 256]", jobs));
        auto r = std::make_shared<SweepResult>();
        std::string warning;
        {
          py::gil_scoped_release release;
          auto load = [&](const std::vector<std::string>& overrides) {
            return LoadSweepPointCase(
                pc.source, overrides,
                ModelCheck(CaseUse::kAnalysis, nullptr, warning.empty() ? &warning : nullptr));
          };
          *r = RunSweep(load, spec, {.jobs = jobs, .track = track, .tip_points = tip_points});
        }
        return py::make_tuple(PySweep{pc.c.name, spec, r}, warning);
      },
      py::arg("case"), py::arg("spec"), py::arg("jobs"), py::arg("track"), py::arg("tip_points"));

  py::class_<PySweepPlan>(m, "SweepPlan")
      .def("__len__", [](const PySweepPlan& p) { return p.r->points.size(); })
      .def(
          "overrides",
          [](const PySweepPlan& p, int i) { return p.r->points.at(i).point.Overrides(); },
          py::arg("index"))
      .def(
          "set_point",
          [](PySweepPlan& p, int i, const py::bytes& b) {
            std::string bytes = b;
            DeserializeSweepPoint(bytes, &p.r->points.at(i));
          },
          py::arg("index"), py::arg("bytes"))
      .def(
          "fail_point",
          [](PySweepPlan& p, int i, const std::string& why) {
            SweepPointResult& sp = p.r->points.at(i);
            sp.result = AnalysisResult{};
            sp.result.mu = sp.input.flight.mu;
            sp.result.failure = why;
            sp.seconds = 0.0;
          },
          py::arg("index"), py::arg("why"))
      .def(
          "finish",
          [](PySweepPlan& p, bool track, int jobs, double seconds) {
            if (track) CrossCheckSweep(p.spec, p.r.get());
            p.r->jobs = jobs;
            p.r->seconds = seconds;
            return PySweep{p.case_name, p.spec, p.r};
          },
          py::arg("track"), py::arg("jobs"), py::arg("seconds"));

  m.def(
      "prepare_sweep",
      [](const PyCase& pc, const SweepSpec& spec) {
        PySweepPlan plan{pc.c.name, pc.source, spec, std::make_shared<SweepResult>()};
        std::string warning;
        {
          py::gil_scoped_release release;
          auto load = [&](const std::vector<std::string>& overrides) {
            return LoadSweepPointCase(
                pc.source, overrides,
                ModelCheck(CaseUse::kAnalysis, nullptr, warning.empty() ? &warning : nullptr));
          };
          *plan.r = PrepareSweep(load, spec);
        }
        return py::make_tuple(plan, warning);
      },
      py::arg("case"), py::arg("spec"));

  // The work of one point on a worker: its case from the source text (nothing read from
  // disk; checked with the CLI's model checks by prepare_sweep on the client), the
  // structure of its line, its analysis; the result as bytes (study/sweep_transport.h).
  m.def(
      "evaluate_point",
      [](const std::string& text, const std::string& path, const std::vector<std::string>& sets,
         const std::vector<std::string>& overrides, int index, int tip_points) {
        std::string bytes;
        {
          py::gil_scoped_release release;
          SweepPointResult p;
          p.point.index = index;
          p.input = LoadSweepPointCase({text, path, sets}, overrides);
          std::string error;
          std::shared_ptr<const Structure> s =
              LineStructure(text, path, sets, overrides, p.input, &error);
          EvaluateSweepPoint(&p, s.get(), error, tip_points);
          bytes = SerializeSweepPoint(p);
        }
        return py::bytes(bytes);
      },
      py::arg("text"), py::arg("path"), py::arg("sets"), py::arg("overrides"), py::arg("index"),
      py::arg("tip_points"));
}
