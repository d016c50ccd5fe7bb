"""Door-sign reading for IANA: find room numbers and name lines in camera images and place them on the map."""
