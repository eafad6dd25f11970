# app/gui: the rigscope GUI executable (owned by the GUI work).
