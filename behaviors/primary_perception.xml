<?xml version="1.0"?>
<!-- Primary perception (thesis §4.2): binarize, extract every object with its holes (smoothed,
     m-sampled, clockwise), select one. Its `roi` output, fed back with delay="1" to the
     camera's roi input, makes later cycles process only a window around the object (§7.3).
     To binarize another way, give `binarizer` another type of the same ports:
     vision.binarize_otsu or vision.binarize_adaptive (tasks/grasp_mission_otsu.xml). -->
<behavior name="primary_perception" doc="Binarization, object extraction and selection of one image.">
  <input name="image" to="binarize.image" doc="Grey or colour image, with its region of interest"/>
  <input name="reference" to="select.reference" doc="Point for the closest/farthest criteria (optional)"/>
  <output name="object" from="select.object" doc="The selected object"/>
  <output name="objects" from="extract.objects" doc="Every object found"/>
  <output name="centroid" from="select.centroid" doc="Centroid of the selected object"/>
  <output name="roi" from="select.roi" doc="Window around the selected object, for the next cycle"/>
  <output name="binary" from="binarize.binary" doc="The binary image"/>
  <output name="threshold" from="binarize.threshold" doc="The grey-level threshold"/>
  <param name="binarizer" type_of="binarize" doc="The type of binarize: vision.binarize_histogram (the histogram valley, §4.2.1), vision.binarize_otsu or vision.binarize_adaptive"/>
  <param name="polarity" to="binarize.polarity" doc="dark_objects, light_objects or automatic"/>
  <param name="smoothing_sigma" to="extract.smoothing_sigma" doc="Gaussian smoothing of the contours"/>
  <param name="m" to="extract.m" doc="m-sampling of the contours"/>
  <param name="min_object_area" to="extract.min_object_area" doc="Smaller objects are noise"/>
  <param name="criterion" to="select.criterion" doc="largest, smallest, closest or farthest"/>
  <param name="exclude_touching_border" to="select.exclude_touching_border" doc="Skip objects cut by the border"/>
  <param name="default_reference_px" to="select.default_reference_px" doc="[u v] measured from until the reference has a value; empty: the image centre"/>
  <param name="roi_margin" to="select.roi_margin" doc="Margin of the active-sensing window"/>

  <component id="binarize" type="vision.binarize_histogram"/>
  <component id="extract" type="vision.extract_objects"/>
  <component id="select" type="vision.select_object"/>
  <connect from="binarize.binary" to="extract.binary"/>
  <connect from="extract.objects" to="select.objects"/>
</behavior>
