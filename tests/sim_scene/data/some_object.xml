<?xml version="1.0"?>
<!-- Stands for an object file in the scene-file tests (they check paths, not objects). -->
<object name="some_object"/>
