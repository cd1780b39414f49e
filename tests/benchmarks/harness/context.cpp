#include "context.h"

namespace planner::bench {

void Context::emit(const Table& table, const std::string& file) {
    table.print();
    table.writeCsv(outDir + "/" + file + ".csv");
    report << "**" << table.title() << "**\n\n" << table.markdown() << "\n";
}

}  // namespace planner::bench
