// rotoraero: aeroelastic stability and response of hingeless rotor blades in forward
// flight (Celi & Friedmann, AIAA J. 1988). Subcommands: see `rotoraero --help`.
//
// Exit status (docs/user-guide.md): 0 success; 1 a computation failed (solver not
// converged, out of memory, standard output not writable); 2 bad input (nothing
// computed); 3 internal error (a bug). Every error ends as one line on stderr.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <string>

#include "apps/commands.h"
#include "core/error.h"

namespace {

// `text` with control characters (user text echoed in messages) shown as '?'.
std::string OneLine(std::string text) {
  for (char& ch : text)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) ch = '?';
  return text;
}

int Error(const std::string& text, int status) {
  std::fprintf(stderr, "rotoraero: %s\n", OneLine(text).c_str());
  return status;
}

// Flushes stdout; a write error there (e.g. `> /dev/full`) fails the run.
int CheckStdout(int status) {
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    const int error = errno;
    std::clearerr(stdout);
    return Error(std::string("error: cannot write to standard output: ") + std::strerror(error),
                 1);
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "rotoraero: aeroelastic stability and response of hingeless helicopter rotor blades\n"
      "in forward flight (coupled flap-lag-torsion, Galerkin finite elements, implicit\n"
      "aerodynamics, Floquet stability; after Celi & Friedmann, AIAA J. 1988).\n"
      "Case files: docs/case-file.md. Quantities are nondimensional (R, 1/Omega, m0).\n"
      "Exit status: 0 success, 1 computation failed, 2 bad input, 3 internal error."};
  app.require_subcommand(1);
  rotoraero::RegisterCommands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return CheckStdout(app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return CheckStdout(app.exit(e));
  } catch (const CLI::ParseError& e) {
    return Error(std::string("error: ") + e.what() + " (see --help)", 2);
  } catch (const rotoraero::InputError& e) {
    return Error(std::string("error: ") + e.what(), 2);
  } catch (const std::bad_alloc&) {
    return Error("error: out of memory", 1);
  } catch (const std::exception& e) {
    return Error(std::string("internal error: ") + e.what() + " (please report)", 3);
  } catch (...) {
    return Error("internal error: unknown exception (please report)", 3);
  }
  return CheckStdout(rotoraero::ExitStatus());
}
