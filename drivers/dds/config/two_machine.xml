<?xml version="1.0" encoding="UTF-8" ?>
<!--
  drivers/dds/config/two_machine.xml — robot and offboard solver on two hosts
  (the paper's Wi-Fi link), unicast only.

  Set on each host before starting hrp2-rt / hrp2-mpc:
    HRP2_DDS_IFACE  this host's interface towards the other (e.g. wlan0, eth0)
    HRP2_DDS_PEER   the other host's address (e.g. 192.168.1.20)
  and use --policy=dds:config=two-machine (robot), --link=dds:config=two-machine
  (solver), with the same domain= on both.

  Multicast is off: on Wi-Fi it is sent at the lowest rate and often
  filtered. MaxMessageSize stays below a 1500-byte MTU so one lost radio frame
  costs one 1.3 kB fragment (repaired by the reliable policy reader), not a
  whole IP-fragmented 14 kB datagram; see README.md "Large messages" (these
  two-host values are reasoned, not measured: this project's machines have
  one host).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="${HRP2_DDS_IFACE}"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <MaxMessageSize>1456B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="${HRP2_DDS_PEER}"/>
        <Peer address="localhost"/>
      </Peers>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="default" max="4MiB"/>
      <MaxSampleSize>2MiB</MaxSampleSize>
    </Internal>
  </Domain>
</CycloneDDS>
