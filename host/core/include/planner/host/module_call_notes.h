#pragma once
// For a host that runs its module calls in a child process (planner-cli): the child tells its
// parent, through a pipe, which module call its main thread is in and, when a module crashes,
// the crash report line (module_crash_report), so the parent can name both after the child died.

namespace planner::host {

// From now on this process writes, as whole lines, to `fd`:
//   "enter MODULE\tWHAT"  the main thread entered a module call (outermost only), WHAT as in
//                         the crash report ("its command 'cli.plan'", "create", ...)
//   "leave"               it returned
//   "crash TEXT"          a module crashed: the report line written to stderr too
// -1 stops it. Set it before any module call; never changed while one runs.
void setModuleCallNoteFd(int fd);

}  // namespace planner::host
