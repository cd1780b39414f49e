#pragma once
// A results table that prints aligned to the terminal and writes itself as CSV.
#include <string>
#include <vector>

namespace planner::bench {

class Table {
public:
    Table(std::string title, std::vector<std::string> columns);
    void add(std::vector<std::string> row);
    void print() const;                         // to stdout, aligned
    void writeCsv(const std::string& path) const;  // atomic: temp file, then rename
    std::string markdown() const;               // for docs/BENCHMARKS.md
    const std::vector<std::vector<std::string>>& rows() const { return rows_; }
    const std::string& title() const { return title_; }

private:
    std::string title_;
    std::vector<std::string> columns_;
    std::vector<std::vector<std::string>> rows_;
};

// Numbers as the tables show them: 3 significant digits, scientific below 1e-3.
std::string num(double value);
std::string num(long long value);

}  // namespace planner::bench
