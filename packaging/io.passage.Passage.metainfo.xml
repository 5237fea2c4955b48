<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.passage.Passage</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>Passage</name>
  <summary>Plan a ship's passage through forecast weather and currents</summary>
  <description>
    <p>
      Passage is a weather-routing planner for ships. It finds the route and
      the engine speed that use the least fuel for a voyage within a time
      limit, taking account of the wind, waves and currents along the way.
    </p>
    <p>Features:</p>
    <ul>
      <li>A map in Mercator or equirectangular projection that shows the whole voyage across the 180° meridian, with land, the Beaufort field, currents and the great circle</li>
      <li>Several routing strategies compared side by side: fuel, CO₂, arrival time and distance</li>
      <li>A per-leg table and a chart of engine speed and ship speed along the selected route</li>
      <li>Export of routes to RTZ, GPX, GeoJSON, KML and CSV, and of the map to PNG and SVG</li>
      <li>A command-line planner, passage-cli, for use without a display</li>
    </ul>
  </description>
  <launchable type="desktop-id">passage.desktop</launchable>
  <icon type="stock">passage</icon>
  <categories>
    <category>Science</category>
    <category>Geography</category>
  </categories>
  <keywords>
    <keyword>ship</keyword>
    <keyword>voyage</keyword>
    <keyword>weather routing</keyword>
    <keyword>navigation</keyword>
  </keywords>
  <provides>
    <binary>passage</binary>
    <binary>passage-cli</binary>
  </provides>
  <requires>
    <display_length compare="ge">768</display_length>
  </requires>
  <supports>
    <control>pointing</control>
    <control>keyboard</control>
  </supports>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-14">
      <description>
        <p>First release: the desktop planner, the command-line planner and route file export.</p>
      </description>
    </release>
  </releases>
</component>
