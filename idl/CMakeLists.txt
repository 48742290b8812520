# The DDS wire contract: .idl files generated to C by Cyclone's idlc (added with the system).
