# drivers/can/: SocketCAN transport, CiA 402 master (a HAL backend), and the
# virtual drives (library + hrp2-vdrives). Onboard code: no MuJoCo.
#   hrp2_can           transports, CANopen/CiA 402 codecs, bus layout/load, the master
#   hrp2_can_vdrives   simulated drives (used by tests, hrp2-vdrives, can:virtual)
#   hrp2_can_backend   `--hal=can:...` parsing and registerCanBackend()
add_library(hrp2_can
  can_transport.cpp
  socketcan_transport.cpp
  seqpacket_transport.cpp
  canopen.cpp
  cia402.cpp
  bus_layout.cpp
  bus_load.cpp
  cia402_master.cpp
  master_cyclic.cpp
  master_lifecycle.cpp)
target_include_directories(hrp2_can PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_can PUBLIC hrp2_hal hrp2_rtcore)
hrp2_target_defaults(hrp2_can)

add_library(hrp2_can_vdrives
  vdrives/virtual_drive.cpp
  vdrives/virtual_bus.cpp
  vdrives/external_plant.cpp)
target_link_libraries(hrp2_can_vdrives PUBLIC hrp2_can hrp2_simlink)
hrp2_target_defaults(hrp2_can_vdrives)

add_library(hrp2_can_backend can_backend.cpp)
target_link_libraries(hrp2_can_backend PUBLIC hrp2_can hrp2_can_vdrives)
hrp2_target_defaults(hrp2_can_backend)

add_executable(hrp2-vdrives vdrives/hrp2_vdrives_main.cpp)
target_link_libraries(hrp2-vdrives PRIVATE hrp2_can_vdrives CLI11::CLI11)
hrp2_target_defaults(hrp2-vdrives)
# GCC 12 reports a false "potential null pointer dereference" inside
# CLI11's detail::split() (std::string relocation) at -O2.
target_compile_options(hrp2-vdrives PRIVATE -Wno-null-dereference)
