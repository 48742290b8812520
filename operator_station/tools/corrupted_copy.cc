#include "operator_station/tools/corrupted_copy.h"

#include <zlib.h>

#include <fstream>
#include <stdexcept>
#include <string>

namespace handpick::tools {
namespace {

// Reads one line (without its newline) from `file`; false at the end.
bool ReadLine(gzFile file, std::string* line) {
  line->clear();
  char buffer[65536];
  while (gzgets(file, buffer, sizeof buffer) != nullptr) {
    *line += buffer;
    if (!line->empty() && line->back() == '\n') {
      line->pop_back();
      return true;
    }
  }
  return !line->empty();
}

void WriteFault(std::size_t kind, const std::string& line, std::ofstream& out,
                InjectedFaults* faults) {
  switch (kind % 3) {
    case 0:
      out << "this line is not JSON\n";
      ++faults->not_json;
      break;
    case 1:
      out << line.substr(0, line.size() / 2) << "\n";
      ++faults->truncated;
      break;
    default:
      out << line << "\n";
      ++faults->repeated;
      break;
  }
}

}  // namespace

InjectedFaults WriteCorruptedCopy(const std::filesystem::path& source,
                                  const std::filesystem::path& target, std::size_t every) {
  gzFile in = gzopen(source.c_str(), "rb");  // reads plain files too
  if (in == nullptr) throw std::runtime_error("cannot open " + source.string() + " for reading");
  std::ofstream out(target);
  if (!out) {
    gzclose(in);
    throw std::runtime_error("cannot create " + target.string());
  }
  InjectedFaults faults;
  std::string line;
  for (std::size_t n = 0; ReadLine(in, &line); ++n) {
    out << line << "\n";
    if (n > 0 && n % every == 0) WriteFault(n / every, line, out, &faults);  // line 0: header
  }
  gzclose(in);
  return faults;
}

}  // namespace handpick::tools
