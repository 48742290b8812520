// handpick-dxl's questions to the person at the keyboard: confirmations of changes that
// persist in the servo, and "do this, then press Enter" steps of the guided commands.
#pragma once

#include <iosfwd>
#include <string>

namespace handpick::dxl_tool {

class Prompter {
 public:
  // Questions go to `out`, answers come from `in`; `assume_yes` (--yes) answers every
  // confirmation with yes without asking (the Enter steps are still asked).
  Prompter(std::istream& in, std::ostream& out, bool assume_yes);

  // Asks `question` [y/N]; true for "y" or "yes". End of input is "no".
  bool Confirm(const std::string& question);
  // Shows `instruction` and waits for Enter; std::runtime_error when the input ends first.
  void WaitForEnter(const std::string& instruction);
  // Shows `text` as information.
  void Say(const std::string& text);

 private:
  std::istream& in_;
  std::ostream& out_;
  bool assume_yes_;
};

}  // namespace handpick::dxl_tool
