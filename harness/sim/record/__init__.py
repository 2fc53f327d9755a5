"""What a flight leaves: its time history in SI, its events and checks, the climb-out and the air segment."""
