#include "fem/modes.h"
#include "apps/commands/commands.h"
#include "apps/commands/exit_status.h"
#include "apps/commands/shared.h"
#include "core/constants.h"

namespace rotoraero {

int RunModesCommand(const ModesCommandOptions& o, std::ostream& out, std::ostream& err) {
  return RunGuarded(err, [&] {
    std::optional<Structure> structure;
    const Case c = LoadElasticCase(o.input, CaseUse::kModes, &structure);
    const Structure& s = *structure;
    WarnSize(c, s, err);
    const ModeSet set = ComputeModes(
        s.mesh, {.uncoupled = o.report.uncoupled, .theta = o.report.collective_deg * kDegToRad});
    if (o.input.format == "json")
      out << JsonText(ModesJson(c.name, s, set, o.report)) << "\n";
    else
      out << ModesTable(c.name, s, set, o.report);
    return int{kExitOk};
  });
}

}  // namespace rotoraero
