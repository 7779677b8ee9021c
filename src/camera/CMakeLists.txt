# sources of src/camera are added here
