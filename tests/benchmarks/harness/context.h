#pragma once
// What every benchmark section shares: the run mode, where results go, and the report.
#include <sstream>
#include <string>

#include "table.h"

namespace planner::bench {

struct Context {
    bool quick = false;
    std::string outDir;          // CSV and PNG files
    std::ostringstream report;   // markdown, written to outDir/report.md at the end

    // Prints the table, writes outDir/<file>.csv, and adds it to the report.
    void emit(const Table& table, const std::string& file);
    // Writes a PNG plot (outDir/<file>.png) and links it from the report.
    void note(const std::string& markdownLine) { report << markdownLine << "\n\n"; }
};

// The sections, in the order main runs them.
void problemsSection(Context& ctx);
void runTimeVsErrorSection(Context& ctx);
void growthSection(Context& ctx);
void meshIndependenceSection(Context& ctx);
void stressSection(Context& ctx);

}  // namespace planner::bench
