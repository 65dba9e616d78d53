# Gestures: synthetic (seeded, exact ground truth) and recordings, preprocessed.


rule make_gesture:
    input:
        recording=recording_file,
    output:
        gesture="{study}/gestures/{gesture}.npz",
    log:
        "{study}/logs/make_gesture/{gesture}.log",
    params:
        entry=gesture_entry,
        fs=param("fs"),
        filter=param("filter"),
        max_gap_s=param("max_gap_s"),
    script:
        "../scripts/make_gesture.py"
