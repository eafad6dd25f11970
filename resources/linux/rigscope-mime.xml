<?xml version="1.0" encoding="UTF-8"?>
<!-- glTF 2.0 types as IANA registered them. shared-mime-info knows them too; this keeps .gltf and .glb
     recognised on systems whose MIME database predates them. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="model/gltf+json">
    <comment>glTF 2.0 model</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.gltf"/>
  </mime-type>
  <mime-type type="model/gltf-binary">
    <comment>glTF 2.0 binary model</comment>
    <magic priority="60">
      <match type="string" value="glTF" offset="0"/>
    </magic>
    <glob pattern="*.glb"/>
  </mime-type>
</mime-info>
