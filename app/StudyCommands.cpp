// Temporary: the study commands arrive with the scheduler (issue 3).
#include "app/Commands.hpp"
namespace rotorsweep::app {
void add_study_commands(CLI::App&, int&) {}
}  // namespace rotorsweep::app
