<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.rigscope.RigScope</id>
  <metadata_license>FSFAP</metadata_license>
  <project_license>MIT</project_license>
  <name>RigScope</name>
  <summary>Inspect rigged glTF characters</summary>
  <developer_name>The RigScope developers</developer_name>
  <description>
    <p>
      RigScope is a desktop tool for character artists and technical artists who inspect rigged
      glTF 2.0 characters (.gltf and .glb), with a command-line companion for batch runs in CI.
    </p>
    <ul>
      <li>A viewport with the skinned mesh, the skeleton and the selected bone</li>
      <li>Bone mapping onto a humanoid taxonomy of 21 types, editable with undo, exported as reusable profiles</li>
      <li>Live bounds of the skinned vertices while a clip plays, compared with the bind-pose bounds</li>
      <li>Keyframe reduction statistics and an optimized copy of the file</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.rigscope.RigScope.desktop</launchable>
  <icon type="stock">org.rigscope.RigScope</icon>
  <categories>
    <category>Graphics</category>
    <category>3DGraphics</category>
  </categories>
  <keywords>
    <keyword>glTF</keyword>
    <keyword>skeleton</keyword>
    <keyword>animation</keyword>
  </keywords>
  <provides>
    <binary>rigscope</binary>
    <binary>rigscope-cli</binary>
    <mediatype>model/gltf+json</mediatype>
    <mediatype>model/gltf-binary</mediatype>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-15">
      <description>
        <p>First release: viewport, bone mapping and profiles, live bounds, keyframe reduction, batch runs.</p>
      </description>
    </release>
  </releases>
</component>
