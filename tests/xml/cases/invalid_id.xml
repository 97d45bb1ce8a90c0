<!-- Ids name components in connections ("id.port") and paths ("composite/id"): only
     letters, digits, '_' and '-'.
     expect: 8: invalid id 'left camera': use letters, digits, '_' and '-' only
     expect: 9: invalid id 'cam.left': use letters, digits, '_' and '-' only
     expect: 10: invalid id 'filter/inner': use letters, digits, '_' and '-' only
-->
<task name="invalid_id">
  <component id="left camera" type="demo.image_source"/>
  <component id="cam.left" type="demo.image_source"/>
  <composite id="filter/inner" file="behaviors/smoother.xml"/>
</task>
