// The program the tests' precompiled header is built with (HandpickPch.cmake); never run.
int main() { return 0; }
