#include "cli/json_report.h"

#include <cstdio>
#include <fstream>

#include "core/common/error.h"

namespace bcs::cli {

bool write_json_report(const Args& args, const nlohmann::json& report) {
  const std::string text = report.dump(2) + "\n";
  if (auto file = args.value("report")) {
    std::ofstream f(*file, std::ios::binary);
    if (!(f << text)) throw Error("cannot write the report to " + *file);
  }
  if (!args.has("json")) return false;
  std::printf("%s", text.c_str());
  return true;
}

}  // namespace bcs::cli
