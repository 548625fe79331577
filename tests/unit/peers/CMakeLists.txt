delpsc_add_gtest(peers_tests LABELS unit SOURCES test_peers.cpp test_child_process.cpp LIBS delpsc_peers delpsc_generators delpsc_verify)
