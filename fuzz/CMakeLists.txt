# Hostile traffic for the bus fuzz test (tools/bus_fuzz, tools/fuzz.sh): well-formed messages with
# hostile values (fuzz_traffic) and byte-level mutations of real packets (packet_mutator).
add_library(davil_fuzz_traffic STATIC fuzz_traffic.cc packet_mutator.cc)
target_include_directories(davil_fuzz_traffic PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(davil_fuzz_traffic PUBLIC davil_node)
