// tests/solver/test_models.h — small MuJoCo models for the solver's tests.
//
// Owns MJCF strings that keep the tests independent of the HRP-2 file and
// fast: a 14-dof floating-base biped with box feet on a floor, a torso, an
// arm with a hand site (motors on every hinge, one physics step of 20 ms,
// soft contacts as in a planning model), and a generator for a free base
// followed by 30 hinges (the policy layout) for the state-difference test.
#pragma once

#include <string>

namespace hrp2::solver::testing {

inline constexpr const char* kToyBipedXml = R"(
<mujoco model="toy_biped">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.02" integrator="Euler" cone="pyramidal" iterations="10"/>
  <size njmax="120" nconmax="30" nstack="100000"/>
  <default>
    <joint damping="1" armature="0.05" limited="true"/>
    <geom solref="0.04 1" friction="1 0.005 0.0001" contype="1" conaffinity="1"/>
    <motor ctrllimited="true" ctrlrange="-150 150"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="base" pos="0 0 0.866">
      <freejoint name="root"/>
      <geom type="box" size="0.1 0.15 0.08" mass="10" contype="0" conaffinity="0"/>
      <site name="base_site" pos="0 0 0"/>
      <body name="torso" pos="0 0 0.1">
        <joint name="waist" axis="0 1 0" range="-30 30"/>
        <geom type="capsule" fromto="0 0 0 0 0 0.4" size="0.08" mass="15" contype="0" conaffinity="0"/>
        <site name="torso_site" pos="0 0 0.2"/>
        <body name="arm" pos="0 -0.2 0.35">
          <joint name="shoulder" axis="0 1 0" range="-180 60"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.25" size="0.04" mass="2" contype="0" conaffinity="0"/>
          <body name="forearm" pos="0 0 -0.25">
            <joint name="elbow" axis="0 1 0" range="-140 0"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.25" size="0.035" mass="1.5" contype="0" conaffinity="0"/>
            <site name="hand" pos="0 0 -0.25"/>
          </body>
        </body>
      </body>
      <body name="rthigh" pos="0 -0.09 -0.08">
        <joint name="rhip_roll" axis="1 0 0" range="-30 30"/>
        <joint name="rhip" axis="0 1 0" range="-120 40"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.35" size="0.05" mass="4" contype="0" conaffinity="0"/>
        <body name="rshank" pos="0 0 -0.35">
          <joint name="rknee" axis="0 1 0" range="0 150"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.35" size="0.04" mass="3" contype="0" conaffinity="0"/>
          <body name="rfoot" pos="0 0 -0.35">
            <joint name="rankle" axis="0 1 0" range="-60 60"/>
            <geom type="box" pos="0.03 0 -0.07" size="0.11 0.06 0.015" mass="1"/>
            <site name="rsole" pos="0.03 0 -0.085"/>
          </body>
        </body>
      </body>
      <body name="lthigh" pos="0 0.09 -0.08">
        <joint name="lhip_roll" axis="1 0 0" range="-30 30"/>
        <joint name="lhip" axis="0 1 0" range="-120 40"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.35" size="0.05" mass="4" contype="0" conaffinity="0"/>
        <body name="lshank" pos="0 0 -0.35">
          <joint name="lknee" axis="0 1 0" range="0 150"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.35" size="0.04" mass="3" contype="0" conaffinity="0"/>
          <body name="lfoot" pos="0 0 -0.35">
            <joint name="lankle" axis="0 1 0" range="-60 60"/>
            <geom type="box" pos="0.03 0 -0.07" size="0.11 0.06 0.015" mass="1"/>
            <site name="lsole" pos="0.03 0 -0.085"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="waist" joint="waist"/>
    <motor name="shoulder" joint="shoulder"/>
    <motor name="elbow" joint="elbow"/>
    <motor name="rhip_roll" joint="rhip_roll"/>
    <motor name="rhip" joint="rhip"/>
    <motor name="rknee" joint="rknee"/>
    <motor name="rankle" joint="rankle"/>
    <motor name="lhip_roll" joint="lhip_roll"/>
    <motor name="lhip" joint="lhip"/>
    <motor name="lknee" joint="lknee"/>
    <motor name="lankle" joint="lankle"/>
  </actuator>
</mujoco>)";

// Free base + 30 hinges about varied axes (no geometry needed).
inline std::string freeBasePlus30HingesXml() {
  std::string xml = "<mujoco><worldbody><body name='b0'><freejoint/><geom size='0.1' mass='1'/>";
  const char* axes[3] = {"1 0 0", "0 1 0", "0 0 1"};
  for (int i = 0; i < 30; ++i) {
    xml += "<body name='b" + std::to_string(i + 1) + "' pos='0 0 0.05'><joint name='j" + std::to_string(i) +
           "' axis='" + axes[i % 3] + "'/><geom size='0.02' mass='0.1'/>";
  }
  for (int i = 0; i < 31; ++i) xml += "</body>";
  xml += "</worldbody></mujoco>";
  return xml;
}

}  // namespace hrp2::solver::testing
