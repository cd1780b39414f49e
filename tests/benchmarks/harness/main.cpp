// planner-bench: run time against error, growth with size, mesh independence and the stability
// stress matrix. Prints the tables, writes CSV and PNG files and a markdown report.
//   planner-bench [--quick] [--out DIR] [--only problems|rte|growth|independence|stress]
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "context.h"
#include "machine.h"
#include "timing.h"

int main(int argc, char** argv) {
    using namespace planner::bench;
    Context ctx;
    ctx.outDir = std::string(PLANNER_SOURCE_DIR) + "/docs/benchmarks";
    std::string only;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--quick") ctx.quick = true;
        else if (a == "--out" && i + 1 < argc) ctx.outDir = argv[++i];
        else if (a == "--only" && i + 1 < argc) only = argv[++i];
        else {
            std::cerr << "usage: planner-bench [--quick] [--out DIR] [--only problems|rte|growth|independence|stress]\n";
            return 2;
        }
    }
    std::filesystem::create_directories(ctx.outDir);
    const std::string machine = machineSummary();
    std::cout << machine << (ctx.quick ? " (quick run)" : "") << "\n";
    ctx.report << "Machine: " << machine << (ctx.quick ? " — quick run" : "") << "\n\n";
    const std::pair<const char*, void (*)(Context&)> sections[] = {
        {"problems", problemsSection},   {"rte", runTimeVsErrorSection}, {"growth", growthSection},
        {"independence", meshIndependenceSection}, {"stress", stressSection}};
    for (const auto& [name, run] : sections) {
        if (!only.empty() && only != name) continue;
        const double s = secondsOf([&] { run(ctx); });
        std::cout << "\n(" << name << ": " << num(s) << " s)\n";
        ctx.report << "_Section " << name << ": " << num(s) << " s of wall time._\n\n";
    }
    std::ofstream(ctx.outDir + "/report" + (only.empty() ? "" : "-" + only) + ".md") << ctx.report.str();
}
