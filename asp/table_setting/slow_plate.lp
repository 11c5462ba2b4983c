% Durations override (gstl plan --durations): moving the plate takes 10 s (Section 7.2.2).
duration(a4, 10, 10).
