#include "core/control/column_names.hpp"

#include <fmt/format.h>

#include "core/params/identifier.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {

std::string column_names_problem(const Controller& controller) {
  for (const auto& [kind, names] :
       {std::pair{"state", controller.state_names()}, {"signal", controller.signal_names()}}) {
    for (const std::string& name : names) {
      if (const std::string problem = name_problem(name, NameKind::kLabel); !problem.empty()) {
        return fmt::format(
            "{} name '{}' of controller '{}': {}; allowed: letters, digits, '.', "
            "'_' and '-' (the name is a column of the run's CSV)",
            kind, printable_excerpt(name), controller.name(), problem);
      }
    }
  }
  return "";
}

}  // namespace ctrlbench
