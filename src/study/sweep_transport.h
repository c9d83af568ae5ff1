// A sweep point's result as bytes, for a sweep whose points are evaluated in other
// processes (the Python package's Dask sweep): doubles travel as their 8 bytes, so the
// result read back is bit for bit the one written.
//
// What travels is everything of the point that the sweep's files, its JSON and the
// MAC cross-check read: mu, trim, the labelled exponents (eigenvectors and
// participations included), the trace check, the tip response, the phase times, the
// quasilinearization's status, message and history (exponents with eigenvectors), the
// Floquet result of the last linearization (transition matrix and exponents), the
// failure and the point's wall time. What stays on the worker: the operating point,
// the basis modes, the mode reference and the periodic interpolants of the response
// and its linearization (AnalysisResult::point, basis_modes, reference,
// response.response, response.linearization).
#pragma once

#include <string>
#include <string_view>

#include "study/sweep.h"

namespace rotoraero {

// point.index, result (the parts above) and seconds.
std::string SerializeSweepPoint(const SweepPointResult& p);

// Reads bytes of SerializeSweepPoint into p->result and p->seconds (p->point and
// p->input are the caller's). Throws std::runtime_error if the bytes are truncated,
// malformed or of another point (index differs from p->point.index).
void DeserializeSweepPoint(std::string_view bytes, SweepPointResult* p);

}  // namespace rotoraero
