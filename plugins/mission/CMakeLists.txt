# The mission package (issue 8): the behaviors of a grasp mission around the visual approach,
# the concurrent safety guard and their motion library; the landmark template set-up of the
# default mission (data/, scripts/make_sim_landmark.sh); the report of a run (report/: plots, HTML).
add_subdirectory(motion)
add_subdirectory(components)
add_subdirectory(baselines)  # the grasp campaign's baseline grasps (naive, antipodal)
add_subdirectory(report)
