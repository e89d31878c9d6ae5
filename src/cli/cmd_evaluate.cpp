#include <stdexcept>

#include "commands.hpp"

namespace raves::cli {

// Reserved: this subcommand's stage is being built; see the README's roadmap.
void addEvaluateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("evaluate", "(coming) evaluate");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'evaluate' is not available in this build yet"); });
}

}  // namespace raves::cli
