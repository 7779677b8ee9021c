# sources of src/scene are added here
