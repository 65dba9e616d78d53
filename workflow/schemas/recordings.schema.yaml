$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  One row of the recordings sheet (config key recordings_sheet, a TSV file with one header
  line; lines starting with # are comments; an empty cell is an unset value). Each row is
  one recording, read from data_dir. The study reads name, file, endpoint, origin, units,
  axes, stretch and max_gap_s (they make the recording's gesture) and role, compress and
  skeleton (its place in the analysis plan and the compression study; an empty cell takes
  the default, which a drafted sheet writes); reason says why; rate and frames are the
  file's own, as recorded, and serve the checks made before any job runs (the length of the
  shortest gesture); subject and licence are for the reader. A list value (a midpoint, the
  three markers of a body frame) is written with semicolons: Derrick:RWRA;Derrick:RWRB.
  A draft sheet for a folder of recordings: dppla-bench sheet DIR.
type: object
additionalProperties: false
required: [name, file, endpoint, origin]
properties:
  name:
    type: string
    pattern: "^[A-Za-z0-9_]+$"
    description: "Name of the gesture (letters, digits, _); an empty cell takes the file's name."
  file:
    type: string
    minLength: 1
    pattern: "\\.(c3d|trc|bvh|tsv|C3D|TRC|BVH|TSV)$"
    description: File inside data_dir (C3D, TRC, BVH or a Qualisys TSV export), a relative path.
  endpoint:
    description: "End-point marker or joint (the wrist, the hand); a list (a;b) means their midpoint."
    oneOf:
      - {type: string, minLength: 1}
      - {type: array, items: {type: string, minLength: 1}, minItems: 2}
  origin:
    description: Origin marker or joint subtracted (the shoulder); a list means their midpoint.
    oneOf:
      - {type: string, minLength: 1}
      - {type: array, items: {type: string, minLength: 1}, minItems: 2}
  units:
    type: [string, "null"]
    enum: [m, mm, cm, dm, in, null]
    description: Length unit when the file declares none (BVH); empty keeps the file's own.
  axes:
    description: "Body frame: a BVH joint, or three markers a;b;c (x along a->b, z normal to abc); empty: the laboratory axes."
    oneOf:
      - {type: string, minLength: 1}
      - {type: array, items: {type: string, minLength: 1}, minItems: 3, maxItems: 3}
      - {type: "null"}
  stretch:
    type: [array, "null"]
    description: "Usable stretch start:stop in frames (0-based, stop excluded; the frames of a config entry); empty: every frame."
    items: {type: integer, minimum: 0}
    minItems: 2
    maxItems: 2
  max_gap_s:
    type: [number, "null"]
    minimum: 0
    description: Longest gap (s) filled for this recording; empty uses the config's max_gap_s.
  role:
    type: string
    enum: [domain, control, stress, other, excluded]
    default: domain
    description: "The recording's role in the analysis plan: domain (a unit of the paper's tallies), control (own table), stress (a stress case judged outside the tallies), other (a check outside the tallies, e.g. simulated gaps), excluded (not run; listed with its reason)."
  compress:
    type: string
    enum: ["yes", "no"]
    default: "yes"
    description: "yes: its end-point enters the rate-distortion study (rate_distortion.gestures chooses the synthetic families)."
  skeleton:
    type: string
    enum: ["yes", "no"]
    default: "no"
    description: "yes: its whole posture (every marker or joint relative to the origin) enters the compression study."
  reason:
    type: [string, "null"]
    description: Why the recording has its role (the summary and the regime table quote it).
  rate:
    type: [number, "null"]
    exclusiveMinimum: 0
    description: "Frame rate of the file (Hz), as recorded; checks only (the study resamples to fs)."
  frames:
    type: [integer, "null"]
    minimum: 1
    description: Number of frames of the file, as recorded; checks only.
  subject:
    type: [string, "null"]
    description: Who was recorded, as the source says; for the reader.
  licence:
    type: [string, "null"]
    description: The recording's own licence; for the reader.
