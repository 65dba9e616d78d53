"""The science of one gesture: build it, differentiate it, key it, correlate, apply.

gestures -> kinematics -> targets -> correlations -> the applications (segmentation and
synthesis), with the stroke breakpoints they share. Nothing here knows of the workflow,
of a sweep or of a report.
"""
