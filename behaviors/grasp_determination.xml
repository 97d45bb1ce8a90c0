<?xml version="1.0"?>
<!-- Grasp determination (thesis §5.2): primary perception (binarize, extract every object with
     its holes, select one) and the grasp search on the selected object's contours. The
     selected grasp is absent when the search finds none; `candidates` and `status` say why.
     Its `roi` output, fed back with delay="1" to the camera's roi input, makes later cycles
     process only a window around the object (§7.3). -->
<behavior name="grasp_determination" doc="Primary perception of one image and the grasp search on the selected object.">
  <input name="image" to="perception.image" doc="Grey or colour image, with its region of interest"/>
  <output name="object" from="perception.object" doc="The selected object"/>
  <output name="grasp" from="search.grasp" doc="The selected grasp; absent when none"/>
  <output name="candidates" from="search.candidates" doc="Every candidate grasp, with the grasp regions"/>
  <output name="status" from="search.status" doc="The grasp search's status and reason"/>
  <output name="roi" from="perception.roi" doc="Window around the selected object, for the next cycle"/>
  <param name="polarity" to="perception.polarity" doc="dark_objects, light_objects or automatic"/>
  <param name="m" to="perception.m" doc="m-sampling of the contours"/>
  <param name="criterion" to="perception.criterion" doc="largest, smallest, closest or farthest"/>
  <param name="alpha_deg" to="search.alpha_deg" doc="Gripper adaptation threshold (contour angle)"/>
  <param name="beta_deg" to="search.beta_deg" doc="Force-closure threshold"/>
  <param name="gamma_px" to="search.gamma_px" doc="Largest distance from the grasp line to the centroid"/>
  <param name="finger_width_px" to="search.finger_width_px" doc="Projected fingertip width"/>
  <param name="max_opening_px" to="search.max_opening_px" doc="Largest opening of the gripper on the image"/>
  <param name="quality_model" to="search.quality_model" doc="Learned quality data file; empty: the hand-set weights"/>

  <behavior id="perception" file="primary_perception.xml"/>
  <component id="search" type="grasp.search"/>
  <connect from="perception.object" to="search.object"/>
</behavior>
