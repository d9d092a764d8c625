<?xml version="1.0" encoding="UTF-8"?>
<!-- The .wcell project file (doc/PROJECT_FORMAT.md): JSON, so file managers open it with WeldCell. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-weldcell-project">
    <comment>WeldCell project</comment>
    <comment xml:lang="de">WeldCell-Projekt</comment>
    <sub-class-of type="application/json"/>
    <icon name="weldcell"/>
    <glob pattern="*.wcell"/>
  </mime-type>
</mime-info>
