// A template that forgot its object.
light_source { <0, 10, -10> rgb 1 }
