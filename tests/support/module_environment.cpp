// Linked into every test program (ccvfh_add_test). Unit tests call the stage libraries in-process,
// and the stock-PCL modules they load are in the tools' folder. The test programs have that folder
// on their run path, but under AddressSanitizer dlopen is called from libasan's interceptor, whose
// run path is not the program's, so the modules were not found; the variable works either way.
// It is only set when absent, so a test (or a user) can point it elsewhere.
#include <cstdlib>

namespace {
const bool kModuleDirSet = [] { return ::setenv("CCVFH_MODULE_DIR", CCVFH_TOOL_DIR, 0) == 0; }();
}  // namespace
