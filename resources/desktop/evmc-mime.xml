<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-evmc-project">
    <comment>EVMC mission project</comment>
    <comment xml:lang="de">EVMC-Missionsprojekt</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.evmc"/>
    <icon name="evmc"/>
  </mime-type>
</mime-info>
