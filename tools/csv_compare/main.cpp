// hocbf-csv-compare GOLDEN.csv ACTUAL.csv [--abs A] [--rel R] [--column NAME:ABS:REL]...
// Exit codes: 0 match, 1 mismatch, 2 bad input (options, missing file, ragged rows).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "csv_compare.hpp"

namespace {

constexpr const char* kUsage =
    "usage: hocbf-csv-compare GOLDEN.csv ACTUAL.csv [--abs A] [--rel R] "
    "[--column NAME:ABS:REL]...\n"
    "  A cell matches when |actual - golden| <= abs + rel * |golden| (defaults 1e-9, 1e-9);\n"
    "  identical text always matches (empty == empty, nan == nan); two integer literals must\n"
    "  be equal unless the column has its own --column tolerance.\n"
    "  Exit: 0 match, 1 mismatch, 2 bad input.\n";

struct Arguments {
  std::vector<std::string> files;
  hocbf::csv_compare::Options options;
};

Arguments parse_arguments(int argc, char** argv) {
  using hocbf::csv_compare::InputError;
  Arguments args;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    std::string value;
    bool has_value = false;
    // Accept both "--abs 1e-6" and "--abs=1e-6".
    if (const auto eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      has_value = true;
    }
    const auto take_value = [&]() -> std::string {
      if (has_value) return value;
      if (i + 1 >= argc) throw InputError(arg + ": a value is required");
      return argv[++i];
    };
    if (arg == "--abs") {
      args.options.defaults.abs = hocbf::csv_compare::parse_tolerance(take_value(), "--abs");
    } else if (arg == "--rel") {
      args.options.defaults.rel = hocbf::csv_compare::parse_tolerance(take_value(), "--rel");
    } else if (arg == "--column") {
      auto [name, tol] = hocbf::csv_compare::parse_column_tolerance(take_value());
      args.options.per_column[name] = tol;
    } else if (arg.size() > 1 && arg[0] == '-') {
      throw InputError(arg + ": unknown option");
    } else {
      args.files.push_back(arg);
    }
  }
  if (args.files.size() != 2) {
    throw InputError("expected two files, GOLDEN.csv and ACTUAL.csv; got " +
                     std::to_string(args.files.size()));
  }
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hocbf::csv_compare;
  if (argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  try {
    const Arguments args = parse_arguments(argc, argv);
    const CsvData golden = read_csv(args.files[0]);
    const CsvData actual = read_csv(args.files[1]);
    const Report report = compare(golden, actual, args.options);
    std::fputs(format_report(report, golden, actual).c_str(), stdout);
    return report.ok() ? 0 : 1;
  } catch (const InputError& e) {
    std::fprintf(stderr, "hocbf-csv-compare: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hocbf-csv-compare: %s\n", e.what());
    return 2;
  }
}
