// The project's CSV tables (validation/csv_table.h): motion files, fall data, reference tables.
#include "tests/fuzz/fuzz_target.h"
#include "validation/csv_table.h"

void fuzzOne(const std::string& bytes) {
    const auto t = exoguard::validation::CsvTable::parse(bytes, "fuzz.csv");
    for (const auto& name : t.getColumnNames()) (void)t.getColumn(name);
}
