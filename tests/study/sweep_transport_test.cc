// A sweep point's result as bytes (study/sweep_transport.h): read back, it gives the
// same sweep documents and files as the original, byte for byte; malformed bytes throw.
// The split sweep (PrepareSweep, EvaluateSweepPoint, CrossCheckSweep) equals RunSweep.
#include "study/sweep_transport.h"

#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "io/case_reader.h"
#include "study/sweep.h"
#include "study/sweep_output.h"

namespace rotoraero {
namespace {

std::string CasePath(const std::string& name) {
  return std::string(ROTORAERO_SOURCE_DIR) + "/cases/" + name;
}

// The sweep's JSON without its timing fields, as text.
std::string Document(const SweepSpec& spec, const SweepResult& r) {
  nlohmann::json j = SweepJson("c", spec, r);
  j.erase("seconds");
  j.erase("jobs");
  for (auto& p : j["points"]) {
    p.erase("seconds");
    p.erase("phase_seconds");
    for (auto& h : p["analysis"]["history"]) h.erase("seconds");
  }
  return j.dump();
}

// A rigid-flap sweep (fast) with one failed point (one trim iteration), and its split
// evaluation with every point through bytes.
struct Sweeps {
  SweepSpec spec = ParseSweepSpec("0.1,0.2,0.3", {"trim.max_iterations=50,1"});
  SweepResult direct, split;
  Sweeps() {
    const CaseSource source = ReadCaseSource(CasePath("rigid-flap.toml"), {});
    auto load = [&](const std::vector<std::string>& o) { return LoadSweepPointCase(source, o); };
    direct = RunSweep(load, spec, {.jobs = 2});
    split = PrepareSweep(load, spec);
    for (SweepPointResult& p : split.points) {
      SweepPointResult remote;  // as on a worker: its own case, its own structure
      remote.point.index = p.point.index;
      remote.input = LoadSweepPointCase(source, p.point.Overrides());
      std::string error;
      std::optional<Structure> s = BuildSweepStructure(remote.input, &error);
      EvaluateSweepPoint(&remote, s ? &*s : nullptr, error);
      DeserializeSweepPoint(SerializeSweepPoint(remote), &p);
    }
    CrossCheckSweep(spec, &split);
  }
};

TEST(SweepTransport, SplitSweepThroughBytesEqualsRunSweep) {
  Sweeps s;
  ASSERT_EQ(s.direct.points.size(), 6u);
  EXPECT_GE(s.direct.failed(), 1);  // a one-iteration trim fails
  EXPECT_EQ(s.split.failed(), s.direct.failed());
  EXPECT_EQ(Document(s.spec, s.split), Document(s.spec, s.direct));
  EXPECT_EQ(SweepExponentTable(s.spec, s.split).ToString(),
            SweepExponentTable(s.spec, s.direct).ToString());
  EXPECT_EQ(SweepTipTable(s.spec, s.split).ToString(), SweepTipTable(s.spec, s.direct).ToString());
  for (size_t i = 0; i < s.direct.points.size(); ++i) {
    const AnalysisResult &a = s.split.points[i].result, &b = s.direct.points[i].result;
    ASSERT_EQ(a.modes.size(), b.modes.size());
    for (size_t k = 0; k < a.modes.size(); ++k) {
      EXPECT_EQ(a.modes[k].eigenvector, b.modes[k].eigenvector);
      EXPECT_EQ(a.modes[k].participations, b.modes[k].participations);
    }
    EXPECT_EQ(a.response.floquet.transition, b.response.floquet.transition);
    EXPECT_EQ(a.trim.residual_history, b.trim.residual_history);
    EXPECT_EQ(a.failure, b.failure);
    for (const auto& [x, y] :
         {std::pair<const SolverSummary*, const SolverSummary*>{&a.trim, &b.trim},
          {&a.response, &b.response},
          {&a.response.floquet, &b.response.floquet}}) {
      EXPECT_EQ(x->termination, y->termination);
      EXPECT_EQ(x->reason, y->reason);
      EXPECT_EQ(x->message, y->message);
    }
  }
}

// The rigid flap has no plain-table start; a flagged iteration travels as one.
TEST(SweepTransport, PlainTableStartRowsTravel) {
  Sweeps s;
  SweepPointResult p = s.direct.points[0];
  ASSERT_GE(p.result.response.history.size(), 2u);
  p.result.response.history[0].plain_start = true;
  SweepPointResult q;
  q.point.index = p.point.index;
  DeserializeSweepPoint(SerializeSweepPoint(p), &q);
  EXPECT_TRUE(q.result.response.history[0].plain_start);
  EXPECT_FALSE(q.result.response.history[1].plain_start);
}

TEST(SweepTransport, BytesReadBackAreWrittenAgainIdentically) {
  Sweeps s;
  for (const SweepPointResult& p : s.direct.points) {
    const std::string bytes = SerializeSweepPoint(p);
    SweepPointResult q;
    q.point.index = p.point.index;
    DeserializeSweepPoint(bytes, &q);
    EXPECT_EQ(SerializeSweepPoint(q), bytes);
    EXPECT_EQ(q.seconds, p.seconds);
  }
}

TEST(SweepTransport, MalformedBytesThrow) {
  Sweeps s;
  const std::string bytes = SerializeSweepPoint(s.direct.points[0]);
  SweepPointResult q;
  q.point.index = s.direct.points[0].point.index;
  for (size_t n : {size_t{0}, size_t{3}, bytes.size() / 2, bytes.size() - 1})
    EXPECT_THROW(DeserializeSweepPoint(bytes.substr(0, n), &q), std::runtime_error) << n;
  EXPECT_THROW(DeserializeSweepPoint(bytes + "x", &q), std::runtime_error);
  q.point.index = 5;  // another point's bytes
  EXPECT_THROW(DeserializeSweepPoint(bytes, &q), std::runtime_error);
}

}  // namespace
}  // namespace rotoraero
