// handpick-monitor: the read-only DDS monitor (see monitor_cli.h).
#include "operator_station/monitor/monitor_cli.h"

int main(int argc, char** argv) { return handpick::monitor::RunMonitorProgram(argc, argv); }
