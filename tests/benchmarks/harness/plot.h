#pragma once
// PNG plots of benchmark series, drawn with VTK's charts (needs an X display: run the
// harness under xvfb-run).
#include <string>
#include <vector>

namespace planner::bench {

struct Series {
    std::string name;
    std::vector<double> x, y;
    bool line = true;  // joined by a line, or points only
};

struct PlotOptions {
    std::string title, xLabel, yLabel;
    bool logX = false, logY = false;
    int width = 900, height = 600;
};

// Returns false (and says why on stderr) when no display is available.
bool writePlotPng(const std::string& path, const std::vector<Series>& series, const PlotOptions& options);

}  // namespace planner::bench
