// Compiled into every tool and test program of a CCVFH_SANITIZE build (CMakeLists.txt).
//
// GCC 12's sanitizer runtime (as LLVM up to 16) intercepts __tls_get_addr and takes a dynamic TLS
// block whose start lies at offset 16 of a page for a pre-2.25 glibc block with a header, reading
// the two words before it as the block's address and size. Blocks of dlopen()ed libraries (the
// libmatio module and HDF5 behind it) land there by chance, and LeakSanitizer's tracer then
// dereferences garbage at exit: "Tracer caught signal 11" after a test that passed (CI at b6decb7,
// SceneBoxLabels.AFileWrittenByLibmatioIsReadBack, once in 260 tests).
// Without the interceptor LeakSanitizer still scans static TLS and every thread's stack.
extern "C" const char* __asan_default_options() { return "intercept_tls_get_addr=0"; }
