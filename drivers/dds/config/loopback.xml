<?xml version="1.0" encoding="UTF-8" ?>
<!--
  drivers/dds/config/loopback.xml — every process on this host, over lo only.

  Used by every test and by `make run`. Multicast off (lo has no MULTICAST
  flag, and qemu-user cannot create a participant with it on), so discovery
  is unicast to 127.0.0.1 at the participant-index ports: up to 50
  participants per domain per host. Give each parallel test its own domain
  id. Large-message settings: see README.md "Large messages" for the
  measurements behind them.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <MaxMessageSize>65500B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="default"/>
      <MaxSampleSize>2MiB</MaxSampleSize>
    </Internal>
  </Domain>
</CycloneDDS>
