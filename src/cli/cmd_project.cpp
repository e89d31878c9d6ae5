#include <stdexcept>

#include "commands.hpp"

namespace raves::cli {

// Reserved: this subcommand's stage is being built; see the README's roadmap.
void addProjectCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("project", "(coming) project");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'project' is not available in this build yet"); });
}

}  // namespace raves::cli
