// Linked into the GUI tests of the sanitizer build only (RIGSCOPE_SANITIZE, see tests/CMakeLists.txt), whose
// link exports this dlclose so that every library of the process calls it instead of the C library's.
//
// Mesa's GLX unloads its OpenGL driver (swrast_dri.so) when Qt closes the X display at exit, before
// LeakSanitizer looks for leaks. The driver's globals then no longer exist: what only they referred to (Mesa
// keeps two 56-byte blocks for the life of the process) is reported as leaked, allocated from an
// "<unknown module>" that no suppression can name (GCC 12's LeakSanitizer cannot match unloaded modules).
// Keeping every library mapped until the process ends lets LeakSanitizer see those globals, and names the
// library of any real leak inside it, as packaging/sanitizers/lsan.supp expects.

extern "C" int dlclose(void* /*handle*/)
{
    return 0; // success: the library stays mapped until the process ends
}
