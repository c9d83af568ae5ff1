#include "apps/commands/exit_status.h"

#include <new>
#include <stdexcept>

#include "core/error.h"

namespace rotoraero {

std::string OneLine(std::string text) {
  for (char& ch : text)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) ch = '?';
  return text;
}

int Fail(std::ostream& err, const std::string& text, int status) {
  err << "rotoraero: " << OneLine(text) << "\n";
  err.flush();
  return status;
}

int StatusOfException(std::exception_ptr e, std::ostream& err) {
  try {
    std::rethrow_exception(e);
  } catch (const InputError& x) {
    return Fail(err, std::string("error: ") + x.what(), kExitBadInput);
  } catch (const FileError& x) {
    return Fail(err, std::string("error: ") + x.what(), kExitFile);
  } catch (const std::bad_alloc&) {
    return Fail(err, "error: out of memory", kExitFailed);
  } catch (const UsageError& x) {
    return Fail(err, std::string("internal error: API misuse: ") + x.what() + " (please report)",
                kExitInternal);
  } catch (const std::exception& x) {
    return Fail(err, std::string("internal error: ") + x.what() + " (please report)",
                kExitInternal);
  } catch (...) {
    return Fail(err, "internal error: unknown exception (please report)", kExitInternal);
  }
}

}  // namespace rotoraero
