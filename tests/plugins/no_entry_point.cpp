// A shared library without the plug-in entry point (the loader's missing-symbol error).
extern "C" int aiauv_not_a_plugin() { return 0; }
