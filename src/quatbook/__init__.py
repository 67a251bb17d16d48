"""quatbook: quaternions for the book *Rotations in 3D and Quaternions*."""
