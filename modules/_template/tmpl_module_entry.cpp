// The tmpl-module module's library: its C entry (planner_module_entry, written by PLANNER_MODULE)
// around the logic. Only the descriptor lives here; the commands are the logic's.
#include "planner/sdk/logic_host.h"
#include "planner/sdk/module.h"
#include "tmpl_module_logic.h"

namespace {

using TmplModuleModule = planner::sdk::LogicModule<planner::tmpl_module::TmplModuleLogic>;

}  // namespace

// The panel folder is relative to the folder the library is in (planner_add_module copies web/ there).
PLANNER_MODULE(TmplModuleModule, "Tmpl module", "0.1.0", "Tmpl module: a module made from the template",
               "tmpl-module/web")
