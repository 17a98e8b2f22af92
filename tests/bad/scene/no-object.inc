// A pov include that forgets to declare KF_Object.
#declare Ball = sphere { 0, 1 }
