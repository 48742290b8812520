#include "robot_server/tools/dxl/prompt.h"

#include <istream>
#include <ostream>
#include <stdexcept>

namespace handpick::dxl_tool {

Prompter::Prompter(std::istream& in, std::ostream& out, bool assume_yes)
    : in_(in), out_(out), assume_yes_(assume_yes) {}

bool Prompter::Confirm(const std::string& question) {
  if (assume_yes_) return true;
  out_ << question << " [y/N] " << std::flush;
  std::string answer;
  if (!std::getline(in_, answer)) {
    out_ << "\n(no answer: input ended; pass --yes to skip this question)\n";
    return false;
  }
  return answer == "y" || answer == "Y" || answer == "yes";
}

void Prompter::WaitForEnter(const std::string& instruction) {
  out_ << instruction << "\n  press Enter when done " << std::flush;
  std::string ignored;
  if (!std::getline(in_, ignored)) {
    throw std::runtime_error("input ended while waiting for: " + instruction +
                             "; nothing further was changed");
  }
}

void Prompter::Say(const std::string& text) { out_ << text << "\n" << std::flush; }

}  // namespace handpick::dxl_tool
