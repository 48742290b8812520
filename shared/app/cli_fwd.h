// CLI11's App, declared only: CLI11 2.1 is header-only and every translation unit that includes
// it compiles its validator objects again (≈ 6 s each), so headers that merely pass a
// CLI::App& around include this, and only the .cc files that add options include CLI11.
#pragma once

namespace CLI {
class App;
}  // namespace CLI
