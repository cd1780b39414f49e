#include "table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace planner::bench {

Table::Table(std::string title, std::vector<std::string> columns) : title_(std::move(title)), columns_(std::move(columns)) {}

void Table::add(std::vector<std::string> row) {
    row.resize(columns_.size());
    rows_.push_back(std::move(row));
}

void Table::print() const {
    std::vector<size_t> width(columns_.size());
    for (size_t c = 0; c < columns_.size(); ++c) {
        width[c] = columns_[c].size();
        for (const auto& r : rows_) width[c] = std::max(width[c], r[c].size());
    }
    std::cout << "\n## " << title_ << "\n";
    auto line = [&](const std::vector<std::string>& cells) {
        for (size_t c = 0; c < cells.size(); ++c) {
            std::cout << (c ? "  " : "") << cells[c] << std::string(width[c] - cells[c].size(), ' ');
        }
        std::cout << "\n";
    };
    line(columns_);
    for (const auto& r : rows_) line(r);
    std::cout.flush();
}

void Table::writeCsv(const std::string& path) const {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        auto cell = [](const std::string& s) {
            if (s.find_first_of(",\"\n") == std::string::npos) return s;
            std::string q = "\"";
            for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
            return q + "\"";
        };
        for (size_t c = 0; c < columns_.size(); ++c) out << (c ? "," : "") << cell(columns_[c]);
        out << "\n";
        for (const auto& r : rows_) {
            for (size_t c = 0; c < r.size(); ++c) out << (c ? "," : "") << cell(r[c]);
            out << "\n";
        }
    }
    std::filesystem::rename(tmp, path);
}

std::string Table::markdown() const {
    std::ostringstream out;
    out << "| " ;
    for (const auto& c : columns_) out << c << " | ";
    out << "\n|";
    for (size_t c = 0; c < columns_.size(); ++c) out << "---|";
    out << "\n";
    for (const auto& r : rows_) {
        out << "| ";
        for (const auto& cell : r) out << cell << " | ";
        out << "\n";
    }
    return out.str();
}

std::string num(double value) {
    if (!std::isfinite(value)) return std::isnan(value) ? "NaN" : (value > 0 ? "inf" : "-inf");
    char buffer[32];
    const double a = std::fabs(value);
    if (a != 0.0 && (a < 1e-3 || a >= 1e6))
        std::snprintf(buffer, sizeof buffer, "%.2e", value);
    else
        std::snprintf(buffer, sizeof buffer, "%.3g", value);
    return buffer;
}

std::string num(long long value) { return std::to_string(value); }

}  // namespace planner::bench
