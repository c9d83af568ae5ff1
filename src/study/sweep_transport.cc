#include "study/sweep_transport.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace rotoraero {

namespace {

// Format tag: changes whenever the layout below changes.
constexpr std::uint32_t kMagic = 0x52415032;  // "RAP2"

class Writer {
 public:
  template <class T>
  requires std::is_arithmetic_v<T>
  void Put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out_.append(b, sizeof(T));
  }
  void Put(const std::string& s) {
    Put<std::uint64_t>(s.size());
    out_.append(s);
  }
  void Put(std::complex<double> z) {
    Put(z.real());
    Put(z.imag());
  }
  template <class Derived>
  void PutMatrix(const Eigen::PlainObjectBase<Derived>& m) {
    Put<std::int64_t>(m.rows());
    Put<std::int64_t>(m.cols());
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) Put(m(i, j));
  }
  void Put(const std::vector<double>& v) {
    Put<std::uint64_t>(v.size());
    for (double x : v) Put(x);
  }
  std::string str() && { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <class T>
  requires std::is_arithmetic_v<T> T Get() {
    Need(sizeof(T));
    T v;
    std::memcpy(&v, in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  template <class T>
  void Get(T* v) {
    *v = Get<T>();
  }
  void Get(std::string* s) {
    const auto n = Size(1);
    s->assign(in_.substr(at_, n));
    at_ += n;
  }
  void Get(std::complex<double>* z) {
    const double re = Get<double>();
    *z = {re, Get<double>()};
  }
  template <class Derived>
  void GetMatrix(Eigen::PlainObjectBase<Derived>* m) {
    const auto rows = Get<std::int64_t>(), cols = Get<std::int64_t>();
    using Scalar = typename Derived::Scalar;
    if (rows < 0 || cols < 0 ||
        (rows > 0 && static_cast<std::uint64_t>(cols) >
                         (in_.size() - at_) / sizeof(Scalar) / static_cast<std::uint64_t>(rows)))
      Fail();
    m->resize(rows, cols);
    for (Eigen::Index j = 0; j < cols; ++j)
      for (Eigen::Index i = 0; i < rows; ++i) Get(&(*m)(i, j));
  }
  void Get(std::vector<double>* v) {
    v->resize(Size(sizeof(double)));
    for (double& x : *v) x = Get<double>();
  }
  // An element count, each element at least `bytes` long.
  std::uint64_t Size(std::uint64_t bytes) {
    const auto n = Get<std::uint64_t>();
    if (n > (in_.size() - at_) / bytes) Fail();
    return n;
  }
  bool done() const { return at_ == in_.size(); }
  [[noreturn]] static void Fail() {
    throw std::runtime_error("sweep point bytes: truncated or malformed");
  }

 private:
  void Need(std::size_t n) const {
    if (in_.size() - at_ < n) Fail();
  }
  std::string_view in_;
  std::size_t at_ = 0;
};

void Put(Writer& w, const SolverSummary& s) {
  w.Put(static_cast<int>(s.termination));
  w.Put(static_cast<int>(s.reason));
  w.Put(s.message);
}

void Get(Reader& r, SolverSummary* s) {
  const int termination = r.Get<int>(), reason = r.Get<int>();
  if (termination < 0 || termination > static_cast<int>(Termination::kNotRun) || reason < 0 ||
      reason > static_cast<int>(TerminationReason::kNonFinite))
    Reader::Fail();
  std::string message;
  r.Get(&message);
  *s = SolverSummary{static_cast<Termination>(termination), static_cast<TerminationReason>(reason),
                     std::move(message)};
}

void Put(Writer& w, const TrimResult& t) {
  w.Put(t.theta0);
  w.Put(t.theta1c);
  w.Put(t.theta1s);
  w.Put(t.alpha_R);
  w.Put(t.lambda);
  w.Put(t.iterations);
  Put(w, static_cast<const SolverSummary&>(t));
  w.PutMatrix(Eigen::VectorXd(t.residuals));
  w.Put(t.residual_history);
  w.Put(t.hub.thrust);
  w.Put(t.hub.h_force);
  w.Put(t.hub.pitch_moment);
  w.Put(t.hub.roll_moment);
  w.Put(t.weight_coefficient);
  w.Put(t.beta0);
  w.Put(t.beta1c);
  w.Put(t.beta1s);
}

void Get(Reader& r, TrimResult* t) {
  r.Get(&t->theta0);
  r.Get(&t->theta1c);
  r.Get(&t->theta1s);
  r.Get(&t->alpha_R);
  r.Get(&t->lambda);
  r.Get(&t->iterations);
  Get(r, static_cast<SolverSummary*>(t));
  Eigen::VectorXd res;
  r.GetMatrix(&res);
  if (res.size() != t->residuals.size()) Reader::Fail();
  t->residuals = res;
  r.Get(&t->residual_history);
  r.Get(&t->hub.thrust);
  r.Get(&t->hub.h_force);
  r.Get(&t->hub.pitch_moment);
  r.Get(&t->hub.roll_moment);
  r.Get(&t->weight_coefficient);
  r.Get(&t->beta0);
  r.Get(&t->beta1c);
  r.Get(&t->beta1s);
}

void Put(Writer& w, const IdentifiedMode& m) {
  w.Put(m.label);
  w.Put(m.type);
  w.Put(m.reference);
  w.Put(m.dominant);
  w.Put(m.exponent);
  w.Put(m.zeta);
  w.Put(m.omega);
  w.Put(m.omega_principal);
  w.Put(m.branch);
  w.Put(m.direction);
  w.Put(m.is_real);
  w.Put(m.participation);
  w.PutMatrix(m.participations);
  w.Put(m.mac);
  w.Put(m.branch_confidence);
  w.Put(m.continued_omega);
  w.Put(m.locked);
  w.Put(m.locked_zeta);
  w.Put(m.ambiguous);
  w.Put(m.note);
  w.PutMatrix(m.eigenvector);
}

void Get(Reader& r, IdentifiedMode* m) {
  r.Get(&m->label);
  r.Get(&m->type);
  r.Get(&m->reference);
  r.Get(&m->dominant);
  r.Get(&m->exponent);
  r.Get(&m->zeta);
  r.Get(&m->omega);
  r.Get(&m->omega_principal);
  r.Get(&m->branch);
  r.Get(&m->direction);
  r.Get(&m->is_real);
  r.Get(&m->participation);
  r.GetMatrix(&m->participations);
  r.Get(&m->mac);
  r.Get(&m->branch_confidence);
  r.Get(&m->continued_omega);
  r.Get(&m->locked);
  r.Get(&m->locked_zeta);
  r.Get(&m->ambiguous);
  r.Get(&m->note);
  r.GetMatrix(&m->eigenvector);
}

void Put(Writer& w, const std::vector<FloquetExponent>& v) {
  w.Put<std::uint64_t>(v.size());
  for (const FloquetExponent& e : v) {
    w.Put(e.multiplier);
    w.Put(e.zeta);
    w.Put(e.omega);
    w.Put(e.trusted);
    w.PutMatrix(e.eigenvector);
  }
}

void Get(Reader& r, std::vector<FloquetExponent>* v) {
  v->resize(r.Size(40));
  for (FloquetExponent& e : *v) {
    r.Get(&e.multiplier);
    r.Get(&e.zeta);
    r.Get(&e.omega);
    r.Get(&e.trusted);
    r.GetMatrix(&e.eigenvector);
  }
}

void Put(Writer& w, const HubLoadCoefficients& c) {
  for (double v : {c.CT, c.CH, c.CY, c.CMx, c.CMy}) w.Put(v);
}

void Get(Reader& r, HubLoadCoefficients* c) {
  for (double* v : {&c->CT, &c->CH, &c->CY, &c->CMx, &c->CMy}) r.Get(v);
}

void Put(Writer& w, const RotorHubLoads& h) {
  w.Put(h.available);
  w.Put(h.note);
  w.Put(h.blades);
  Put(w, h.mean);
  Put(w, h.vibratory);
}

void Get(Reader& r, RotorHubLoads* h) {
  r.Get(&h->available);
  r.Get(&h->note);
  r.Get(&h->blades);
  Get(r, &h->mean);
  Get(r, &h->vibratory);
}

}  // namespace

std::string SerializeSweepPoint(const SweepPointResult& p) {
  Writer w;
  const AnalysisResult& a = p.result;
  w.Put(kMagic);
  w.Put(p.point.index);
  w.Put(p.seconds);
  w.Put(a.mu);
  w.Put(static_cast<int>(a.trim_type));
  Put(w, a.trim);
  Put(w, a.rigid_trim);
  Put(w, a.hub_loads);
  w.Put<std::uint64_t>(a.modes.size());
  for (const IdentifiedMode& m : a.modes) Put(w, m);
  w.Put(a.trace.sum_exponents);
  w.Put(a.trace.mean_trace);
  w.Put(a.tip.psi_deg);
  w.Put(a.tip.flap);
  w.Put(a.tip.lag);
  w.Put(a.tip.torsion_deg);
  w.Put<std::uint64_t>(a.times.seconds.size());
  for (double s : a.times.seconds) w.Put(s);
  const QuasilinearizationReport& q = a.response;
  Put(w, static_cast<const SolverSummary&>(q));
  w.Put<std::uint64_t>(q.history.size());
  for (const QuasilinearizationIteration& it : q.history) {
    w.Put(it.iteration);
    w.Put(it.response_change);
    w.Put(it.exponent_change);
    Put(w, it.exponents);
    w.Put(it.function_evaluations);
    w.Put(it.model_evaluations);
    w.Put(it.steps);
    w.Put(it.seconds);
    w.Put<int>(it.plain_start ? 1 : 0);
  }
  Put(w, static_cast<const SolverSummary&>(q.floquet));
  w.PutMatrix(q.floquet.transition);
  Put(w, q.floquet.exponents);
  w.Put(q.floquet.rhs_evaluations);
  w.Put(q.floquet.steps);
  w.Put(a.failure);
  return std::move(w).str();
}

void DeserializeSweepPoint(std::string_view bytes, SweepPointResult* p) {
  Reader r(bytes);
  if (r.Get<std::uint32_t>() != kMagic) Reader::Fail();
  if (r.Get<int>() != p->point.index)
    throw std::runtime_error("sweep point bytes: of another point");
  SweepPointResult out;
  r.Get(&out.seconds);
  AnalysisResult& a = out.result;
  r.Get(&a.mu);
  const int trim_type = r.Get<int>();
  if (trim_type < static_cast<int>(TrimType::kPropulsive) ||
      trim_type > static_cast<int>(TrimType::kWindTunnel))
    Reader::Fail();
  a.trim_type = static_cast<TrimType>(trim_type);
  Get(r, &a.trim);
  Get(r, &a.rigid_trim);
  Get(r, &a.hub_loads);
  a.modes.resize(r.Size(1));
  for (IdentifiedMode& m : a.modes) Get(r, &m);
  r.Get(&a.trace.sum_exponents);
  r.Get(&a.trace.mean_trace);
  r.Get(&a.tip.psi_deg);
  r.Get(&a.tip.flap);
  r.Get(&a.tip.lag);
  r.Get(&a.tip.torsion_deg);
  if (r.Get<std::uint64_t>() != a.times.seconds.size()) Reader::Fail();
  for (double& s : a.times.seconds) r.Get(&s);
  QuasilinearizationReport& q = a.response;
  Get(r, static_cast<SolverSummary*>(&q));
  q.history.resize(r.Size(1));
  for (QuasilinearizationIteration& it : q.history) {
    r.Get(&it.iteration);
    r.Get(&it.response_change);
    r.Get(&it.exponent_change);
    Get(r, &it.exponents);
    r.Get(&it.function_evaluations);
    r.Get(&it.model_evaluations);
    r.Get(&it.steps);
    r.Get(&it.seconds);
    const int plain = r.Get<int>();
    if (plain != 0 && plain != 1) Reader::Fail();
    it.plain_start = plain == 1;
  }
  Get(r, static_cast<SolverSummary*>(&q.floquet));
  r.GetMatrix(&q.floquet.transition);
  Get(r, &q.floquet.exponents);
  r.Get(&q.floquet.rhs_evaluations);
  r.Get(&q.floquet.steps);
  r.Get(&a.failure);
  if (!r.done()) Reader::Fail();
  p->result = std::move(out.result);
  p->seconds = out.seconds;
}

}  // namespace rotoraero
