// libFuzzer target for the case loader (docs/validation.md, "Reliability checks"): any byte
// string given to read_case_text must either load or throw InputError, the one-line error the
// CLI prints. Anything else (another exception, a crash, a hang, an AddressSanitizer or
// UndefinedBehaviorSanitizer report, a leak) is a bug. Built by the `fuzz` preset (clang);
// tools/test.sh runs it for a bounded time from the seed corpus (xml_cases/, tests/bad_input/).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "case/case_def.hpp"
#include "core/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const talus::CaseDef cd = talus::read_case_text(text, "fuzz.xml");
    (void)cd;
  } catch (const talus::InputError& e) {
    // The expected refusal: it must be one line that names the file.
    const std::string m = e.what();
    if (m.find('\n') != std::string::npos || m.rfind("fuzz.xml", 0) != 0) {
      std::fprintf(stderr, "InputError is not one line starting with the file: \"%s\"\n", m.c_str());
      std::abort();
    }
  }
  return 0;
}
