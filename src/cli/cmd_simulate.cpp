#include <stdexcept>

#include "commands.hpp"

namespace raves::cli {

// Reserved: this subcommand's stage is being built; see the README's roadmap.
void addSimulateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("simulate", "(coming) simulate");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'simulate' is not available in this build yet"); });
}

}  // namespace raves::cli
