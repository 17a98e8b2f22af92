// A template whose scenery block has a line the viewer cannot read: keyframe refuses
// it at its line and column before writing anything.
#declare KF_Object = sphere { 0, 1 }
// keyframe-scenery: begin
#declare KF_Ground_Dark = <0.9, 0.1, 0.1>;
#declare KF_Fog_Distance = 20 * 2;
// keyframe-scenery: end
