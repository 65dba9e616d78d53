# Gestures: synthetic (seeded, exact ground truth) and recordings, preprocessed.


rule make_gesture:
    output:
        gesture="results/gestures/{gesture}.npz",
    params:
        entry=gesture_entry,
    log:
        "logs/make_gesture/{gesture}.log",
    script:
        "../scripts/make_gesture.py"
