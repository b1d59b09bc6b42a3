#version 330 core
// The picking pass: the cell id into an R32UI attachment (0 where nothing is drawn).
flat in uint v_id;

out uint o_id;

void main() {
    o_id = v_id;
}
