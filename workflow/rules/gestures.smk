# Gestures: synthetic (seeded, exact ground truth) and recordings, preprocessed.


rule make_gesture:
    output:
        gesture="results/gestures/{gesture}.npz",
    log:
        "logs/make_gesture/{gesture}.log",
    params:
        entry=gesture_entry,
    script:
        "../scripts/make_gesture.py"
