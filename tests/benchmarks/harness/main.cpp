// planner-bench: placeholder main until the problems and sweeps land.
#include <iostream>

#include "machine.h"
#include "plot.h"
#include "table.h"

int main() {
    std::cout << planner::bench::machineSummary() << "\n";
    planner::bench::Table t("demo", {"a", "b"});
    t.add({"1", planner::bench::num(0.000123)});
    t.print();
    planner::bench::writePlotPng("/tmp/demo.png", {{"s", {1, 10, 100}, {1, 0.1, 0.01}, true}},
                                 {"demo", "x", "y", true, true, 900, 600});
}
