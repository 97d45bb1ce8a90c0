<!-- The landmark template of thesis figure 6.2 for the simulated gripper: a thin light card,
     96 mm wide (about the gripper's largest opening, 100 mm) and 40 mm deep. Its long side
     nearest the fingers becomes the landmark segment (scripts/make_sim_landmark.sh). -->
<object name="landmark_template" description="the landmark template card of thesis figure 6.2" thickness_m="0.002" density_kg_m3="700" friction="0.6">
  <outline>-0.048 -0.020  0.048 -0.020  0.048 0.020  -0.048 0.020</outline>
</object>
