// dovetail: the command-line entry point. Each command lives in its own file.
#include <iostream>
#include <string>
#include <vector>

#include "app/clearance_command.h"
#include "app/compare_command.h"
#include "bench/paper_assignments.h"
#include "app/info_command.h"
#include "app/make_samples_command.h"
#include "app/plan_check_command.h"
#include "app/register_command.h"
#include "app/render_command.h"
#include "app/sweep_command.h"
#include "app/replay_command.h"
#ifdef DOVETAIL_HAS_UI
#include "app/view_command.h"
#endif

namespace {
const char* const kUsage =
    "usage: dovetail COMMAND [arguments]\n"
    "commands:\n"
    "  render SCENE.json -o OUT.png   render a scene offscreen (see dovetail render --help)\n"
    "  info PATH                      what a volume file, DICOM folder or mesh file holds, as JSON\n"
    "  make-samples [FOLDER] [--mri M] write the sample scenes' synthetic meshes (and vessels for M)\n"
    "  replay S.jsonl -o DIR          render a recorded session's frames headless (see dovetail replay --help)\n"
    "  compare A B                    error metrics between two images (see dovetail compare --help)\n"
    "  sweep SCENE.json [--slices L]  frame time against error over settings (see dovetail sweep --help)\n"
    "  clearance SCENE.json --mesh M  distance from a mesh to a structure (see dovetail clearance --help)\n"
    "  register --fixed F --moving M  landmark registration: transform, FRE, TRE (see dovetail register --help)\n"
    "  plan-check PLAN.json           a saved plan's registrations and measurements (see --help)\n"
    "  view SCENE.json                open the interactive viewer\n";
}

int main(int argc, char** argv) {
    // render.slab_assignment's alternatives, for the benchmarks (bench/).
    dovetail::paper_assignments::provide();
    std::vector<std::string> words(argv + 1, argv + argc);
    if (words.empty() || words[0] == "--help" || words[0] == "-h" || words[0] == "help") {
        std::cout << kUsage;
        return words.empty() ? 2 : 0;
    }
    std::string command = words[0];
    std::vector<std::string> rest(words.begin() + 1, words.end());
    bool wantsHelp = !rest.empty() && (rest[0] == "--help" || rest[0] == "-h");
    if (command == "render") {
        if (wantsHelp) {
            std::cout << dovetail::kRenderUsage;
            return 0;
        }
        return dovetail::runRenderCommand(rest);
    }
    if (command == "info") {
        if (wantsHelp) {
            std::cout << dovetail::kInfoUsage;
            return 0;
        }
        return dovetail::runInfoCommand(rest);
    }
    if (command == "replay") {
        if (wantsHelp) {
            std::cout << dovetail::kReplayUsage;
            return 0;
        }
        return dovetail::runReplayCommand(rest);
    }
    if (command == "register") {
        if (wantsHelp) {
            std::cout << dovetail::kRegisterUsage;
            return 0;
        }
        return dovetail::runRegisterCommand(rest);
    }
    if (command == "plan-check") {
        if (wantsHelp) {
            std::cout << dovetail::kPlanCheckUsage;
            return 0;
        }
        return dovetail::runPlanCheckCommand(rest);
    }
    if (command == "make-samples") return dovetail::runMakeSamplesCommand(rest);
    if (command == "compare") {
        if (wantsHelp) {
            std::cout << dovetail::kCompareUsage;
            return 0;
        }
        return dovetail::runCompareCommand(rest);
    }
    if (command == "clearance") {
        if (wantsHelp) {
            std::cout << dovetail::kClearanceUsage;
            return 0;
        }
        return dovetail::runClearanceCommand(rest);
    }
    if (command == "sweep") {
        if (wantsHelp) {
            std::cout << dovetail::kSweepUsage;
            return 0;
        }
        return dovetail::runSweepCommand(rest);
    }
#ifdef DOVETAIL_HAS_UI
    if (command == "view") {
        if (wantsHelp) {
            std::cout << dovetail::kViewUsage;
            return 0;
        }
        return dovetail::runViewCommand(rest);
    }
#endif
    std::cerr << "dovetail: unknown command '" << command << "'\n\n" << kUsage;
    return 2;
}
