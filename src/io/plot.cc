#include "io/plot.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "core/error.h"
#include "core/format.h"
#include "io/table_writer.h"

extern char** environ;

namespace rotoraero {

namespace {

namespace fs = std::filesystem;

constexpr int kGnuplotTimeoutMs = 60000;
// Okabe-Ito colours (distinguishable with colour-blindness), then black and grey.
constexpr std::array<const char*, 8> kColors = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                "#E69F00", "#56B4E9", "#000000", "#999999"};
// Filled circle, square, triangle, inverted triangle, diamond; open circle, square.
constexpr std::array<int, 7> kPointTypes = {7, 5, 9, 11, 13, 6, 4};
constexpr const char* kUnstableFill = "#FBE3DF";
constexpr const char* kFont = "DejaVu Sans,13";

// `s` as a gnuplot single-quoted string (a quote is doubled; newlines become spaces).
std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "''";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "'";
}

std::string AxisLabel(const PlotAxis& a) {
  return a.unit.empty() ? a.label : a.label + " [" + a.unit + "]";
}

// 1-based column of `name`, 0 if absent.
int ColumnIndex(const std::vector<std::string>& columns, const std::string& name) {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? 0 : static_cast<int>(it - columns.begin()) + 1;
}

// The first column the spec names that is not in `columns`, if any.
std::optional<std::string> MissingColumn(const PlotSpec& spec,
                                         const std::vector<std::string>& columns) {
  auto missing = [&](const std::string& c) { return ColumnIndex(columns, c) == 0; };
  if (missing(spec.x)) return spec.x;
  if (!spec.x_tic_labels.empty() && missing(spec.x_tic_labels)) return spec.x_tic_labels;
  for (const PlotSeries& s : spec.series) {
    if (missing(s.y)) return s.y;
    for (const PlotFilter& f : s.where) {
      if (missing(f.column)) return f.column;
    }
  }
  return std::nullopt;
}

// Header fields of a CSV line (RFC 4180 quoting).
std::vector<std::string> ParseCsvHeader(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

std::string WithStyle(SeriesStyle style, int line_style) {
  switch (style) {
    case SeriesStyle::kLinesPoints:
      return fmt::format("with linespoints ls {}", line_style);
    case SeriesStyle::kLines:
      return fmt::format("with lines ls {}", line_style);
    case SeriesStyle::kPoints:
      return fmt::format("with points ls {}", line_style);
    case SeriesStyle::kDashed:
      return fmt::format("with lines ls {} dt 2", line_style);
    case SeriesStyle::kBoxes:
      return fmt::format("with boxes ls {} fillstyle solid 0.8 border lc rgb '#404040'",
                         line_style);
  }
  return "";
}

struct RunResult {
  bool ok = false;
  std::string message;  // why not ok
  std::string warning;  // the first warning gnuplot printed, if any
};

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

// The first warning in gnuplot's stderr ("\"x.gp\" line 3: warning: ..."), or "".
std::string FirstWarning(const std::string& err) {
  for (const std::string& line : Lines(err)) {
    if (line.find("warning:") != std::string::npos) return line;
  }
  return "";
}

// The error in gnuplot's stderr: gnuplot echoes the failing command and a "^" under
// it, then "\"x.gp\" line 3: message". That last line, or the first non-blank one.
std::string ErrorLine(const std::string& err) {
  std::string first;
  for (const std::string& line : Lines(err)) {
    if (line.find("\" line ") != std::string::npos && line.find("warning:") == std::string::npos) {
      return line;
    }
    if (first.empty() && line.find_first_not_of(" \t\r^") != std::string::npos) first = line;
  }
  return first;
}

RunResult Failure(std::string message) {
  RunResult r;
  r.message = std::move(message);
  return r;
}

// Runs `program script` in `dir` with stdin and stdout on /dev/null, collecting stderr.
RunResult RunGnuplot(const fs::path& program, const fs::path& dir, const std::string& script) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    return Failure("cannot run gnuplot: " +
                   std::error_code(errno, std::generic_category()).message());
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 2);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  // The child changes directory before exec: a relative program path must not move.
  std::error_code ec;
  const std::string program_text =
      program.has_parent_path() ? fs::absolute(program, ec).string() : program.string();
  std::vector<char*> argv = {const_cast<char*>(program_text.c_str()),
                             const_cast<char*>(script.c_str()), nullptr};
  pid_t pid = 0;
  const int spawn_error =
      posix_spawnp(&pid, program_text.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  if (spawn_error != 0) {
    ::close(pipe_fds[0]);
    return Failure("cannot run " + program_text + ": " +
                   std::error_code(spawn_error, std::generic_category()).message());
  }

  std::string err;
  bool timed_out = false;
  bool poll_failed = false;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(kGnuplotTimeoutMs);
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{pipe_fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) {
      (ready == 0 ? timed_out : poll_failed) = true;
      break;
    }
    char buffer[4096];
    const ssize_t n = ::read(pipe_fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    if (err.size() < 65536) err.append(buffer, static_cast<size_t>(n));
  }
  ::close(pipe_fds[0]);
  if (timed_out || poll_failed) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) {
    return Failure(
        fmt::format("gnuplot took more than {} s and was stopped", kGnuplotTimeoutMs / 1000));
  }
  if (poll_failed) return Failure("cannot read gnuplot's messages; gnuplot was stopped");
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    RunResult r;
    r.ok = true;
    r.warning = FirstWarning(err);
    return r;
  }
  std::string why = WIFEXITED(status) ? fmt::format("exit status {}", WEXITSTATUS(status))
                                      : fmt::format("signal {}", WTERMSIG(status));
  const std::string line = ErrorLine(err);
  return Failure(line.empty() ? why : why + ": " + line);
}

std::optional<fs::path> SearchPath(const char* program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string_view rest(path);
  while (true) {
    const size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    const fs::path candidate = fs::path(dir.empty() ? "." : std::string(dir)) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) {
      return fs::absolute(candidate, ec);
    }
    if (colon == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
}

}  // namespace

PlotSpec TipTorsionPlot(std::string title) {
  return {.title = std::move(title),
          .x = "psi_deg",
          .x_axis = {"azimuth ψ", "deg"},
          .y_axis = {"elastic torsion at the tip φ", "deg"},
          .x_min = 0.0,
          .x_max = 360.0,
          .x_tic = 45.0,
          .zero_line = true};
}

const std::optional<fs::path>& FindGnuplot() {
  static const std::optional<fs::path> found = SearchPath("gnuplot");
  return found;
}

std::string GnuplotScript(const PlotSpec& spec, const std::string& data_file,
                          const std::vector<std::string>& columns, const std::string& name) {
  ROTORAERO_ASSERT(!MissingColumn(spec, columns));
  std::string s;
  s += fmt::format("# {}.gp: written by rotoraero. Edit it, then run `gnuplot {}.gp` in this\n",
                   name, name);
  s += "# directory to remake the PNG and SVG (docs/plots.md).\n";
  s += "# Columns of the data:";
  for (size_t i = 0; i < columns.size(); ++i) s += fmt::format(" {}={}", i + 1, columns[i]);
  s += "\n\n";
  s += "set encoding utf8\n";
  s += "set datafile separator comma\n";
  s += "# nan values are skipped; lines join their neighbours\n";
  s += "set datafile missing NaN\n";
  s += "data = " + Quote(data_file) + "\n\n";

  s += "set title " + Quote(spec.title) + " font ',15'\n";
  s += "set xlabel " + Quote(AxisLabel(spec.x_axis)) + "\n";
  s += "set ylabel " + Quote(AxisLabel(spec.y_axis)) + "\n";
  s += "set grid xtics ytics lt 1 lc rgb '#D0D0D0' lw 1\n";
  s += "set key outside right top spacing 1.3\n";
  s += "set border lw 1.2\n";
  s += "set tics nomirror out\n";
  s += spec.x_tic_labels.empty() ? "set mxtics\nset mytics\n" : "set mytics\n";
  if (spec.x_min || spec.x_max)
    s += fmt::format("set xrange [{}:{}]\n", spec.x_min ? FormatDouble(*spec.x_min) : "*",
                     spec.x_max ? FormatDouble(*spec.x_max) : "*");
  if (spec.y_min) s += fmt::format("set yrange [{}:*]\n", FormatDouble(*spec.y_min));
  if (spec.x_tic > 0) s += fmt::format("set xtics {}\n", FormatDouble(spec.x_tic));
  if (spec.x_log) s += "set logscale x\nset format x '1e%L'\n";
  if (!spec.x_tic_labels.empty()) s += "set boxwidth 0.6\nset xtics rotate by -20\n";
  s += "\n";

  for (size_t i = 0; i < spec.series.size(); ++i) {
    s += fmt::format("set style line {} lc rgb '{}' lw 2 pt {} ps 1.2\n", i + 1,
                     kColors[i % kColors.size()], kPointTypes[i % kPointTypes.size()]);
  }
  if (spec.shade_unstable) {
    s += "# room above y = 0, so the unstable band shows when every value is negative\n";
    s += "set offsets 0, 0, graph 0.06, 0\n";
    s += fmt::format(
        "set object 1 rectangle from graph 0, first 0 to graph 1, graph 1 behind "
        "fillcolor rgb '{}' fillstyle solid 1.0 noborder  # y > 0\n",
        kUnstableFill);
  }
  s += "\n";

  std::vector<std::string> items;
  if (spec.zero_line) items.push_back("0 with lines lc rgb '#404040' lw 1.5 dt 2 notitle");
  const int x = ColumnIndex(columns, spec.x);
  for (size_t i = 0; i < spec.series.size(); ++i) {
    const PlotSeries& series = spec.series[i];
    const int y = ColumnIndex(columns, series.y);
    std::string y_expr = fmt::format("column({})", y);
    if (!series.where.empty()) {
      std::string condition;
      for (const PlotFilter& f : series.where) {
        if (!condition.empty()) condition += " && ";
        condition +=
            fmt::format("strcol({}) eq {}", ColumnIndex(columns, f.column), Quote(f.value));
      }
      y_expr = condition + " ? " + y_expr + " : NaN";
    }
    const std::string tics =
        spec.x_tic_labels.empty()
            ? ""
            : fmt::format(":xtic(strcol({}))", ColumnIndex(columns, spec.x_tic_labels));
    items.push_back(fmt::format("data skip 1 using (column({})):({}){} {} {}", x, y_expr, tics,
                                WithStyle(series.style, static_cast<int>(i) + 1),
                                series.title.empty() ? "notitle" : "title " + Quote(series.title)));
  }
  if (spec.shade_unstable) {
    items.push_back(
        fmt::format("keyentry with boxes fillcolor rgb '{}' fillstyle solid 1.0 "
                    "noborder title {}",
                    kUnstableFill, Quote(spec.unstable_title)));
  }
  std::string plot = "plot";
  for (size_t i = 0; i < items.size(); ++i) {
    plot += (i == 0 ? " " : ", \\\n     ") + items[i];
  }

  s +=
      fmt::format("set terminal pngcairo size 900,600 noenhanced font '{}' linewidth 1.2\n", kFont);
  s += "set output " + Quote(name + ".png") + "\n";
  s += plot + "\n\n";
  s += fmt::format(
      "set terminal svg size 900,600 dynamic noenhanced font '{}' background rgb 'white'\n", kFont);
  s += "set output " + Quote(name + ".svg") + "\n";
  s += "replot\n";
  s += "unset output\n";
  return s;
}

PlotResult WritePlot(const fs::path& data, const PlotSpec& spec, const std::string& name) {
  return WritePlot(data, spec, name, FindGnuplot());
}

PlotResult WritePlot(const fs::path& data, const PlotSpec& spec, const std::string& name,
                     const std::optional<fs::path>& gnuplot) {
  PlotResult r;
  const std::string stem = name.empty() ? data.stem().string() : name;
  const fs::path dir = data.has_parent_path() ? data.parent_path() : fs::path(".");
  r.script = dir / (stem + ".gp");
  r.png = dir / (stem + ".png");
  r.svg = dir / (stem + ".svg");

  std::ifstream in(data);
  std::string header;
  if (!in || !std::getline(in, header)) {
    r.message = "cannot plot " + data.string() + ": cannot read it";
    return r;
  }
  const std::vector<std::string> columns = ParseCsvHeader(header);
  if (const auto missing = MissingColumn(spec, columns)) {
    r.message = "cannot plot " + data.string() + ": no column '" + *missing + "'";
    return r;
  }
  try {
    WriteFileAtomic(r.script, GnuplotScript(spec, data.filename().string(), columns, stem));
  } catch (const FileError& e) {
    r.message = std::string("cannot write the plot script: ") + e.what();
    return r;
  }
  if (!gnuplot) {
    r.status = PlotStatus::kNoGnuplot;
    r.message =
        "gnuplot not found on PATH: no PNG/SVG plots; the .gp scripts are written "
        "(install gnuplot and run them)";
    return r;
  }
  std::error_code ec;
  fs::remove(r.png, ec);
  fs::remove(r.svg, ec);
  const RunResult run = RunGnuplot(*gnuplot, dir, r.script.filename().string());
  if (run.ok && fs::exists(r.png, ec) && fs::exists(r.svg, ec)) {
    r.status = PlotStatus::kOk;
    if (!run.warning.empty()) r.message = "gnuplot warning: " + run.warning;
    return r;
  }
  // No partial or empty image is left to look current.
  fs::remove(r.png, ec);
  fs::remove(r.svg, ec);
  r.message = "gnuplot failed on " + r.script.string() + ": " +
              (run.ok ? std::string("no PNG/SVG produced") : run.message);
  return r;
}

}  // namespace rotoraero
