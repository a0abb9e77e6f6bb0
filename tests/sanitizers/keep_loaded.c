// Preloaded into every process of the asan suite: keeps the shared libraries listed in FACET_KEEP_LOADED
// (colon-separated paths) mapped until the process exits.
//
// Why: Mesa's drivers and the Vulkan validation layer are unloaded at eglTerminate and vkDestroyInstance,
// and take with them the globals that point at the allocations they keep for the life of the process.
// LeakSanitizer, which scans at exit, then reports those as leaks from unknown code. Kept mapped, their
// globals are roots again. Nothing is suppressed: a leak of Facet's own is reported as before.
// Opened RTLD_LOCAL, the libraries interpose no symbol; in programs without AddressSanitizer (Python,
// Xvfb) this does nothing.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

__attribute__((constructor)) static void keepLoaded(void) {
    if (!dlsym(RTLD_DEFAULT, "__asan_init")) return;
    const char* list = getenv("FACET_KEEP_LOADED");
    if (!list) return;
    char path[4096];
    for (const char* start = list; *start;) {
        const char* end = strchr(start, ':');
        const size_t length = end ? (size_t)(end - start) : strlen(start);
        if (length > 0 && length < sizeof path) {
            memcpy(path, start, length);
            path[length] = '\0';
            if (!dlopen(path, RTLD_LAZY | RTLD_LOCAL | RTLD_NODELETE))
                fprintf(stderr, "facet-keep-loaded: %s\n", dlerror());
        }
        if (!end) break;
        start = end + 1;
    }
}
